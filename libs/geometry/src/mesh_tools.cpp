// SPDX-License-Identifier: Apache-2.0
// Plain mesh helpers: the check's words, transforms, meshes made in code, an STL writer.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "scree/geometry/mesh.h"

namespace scree::geometry {
namespace {

std::string format(const char* fmt, double a, double b, double c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace

std::string MeshCheck::summary() const {
  std::ostringstream s;
  s << (closed() ? "closed" : "open");
  if (!holes.empty()) s << " (" << holes.size() << (holes.size() == 1 ? " hole" : " holes") << ")";
  if (shells > 1) s << ", " << shells << " separate pieces";
  if (!hasDefects()) {
    s << ", no defects";
    return s.str();
  }
  const std::pair<std::size_t, const char*> defects[] = {
      {duplicate_vertices, "duplicate vertices"},
      {degenerate_triangles, "degenerate triangles"},
      {duplicate_triangles, "duplicate triangles"},
      {non_manifold_edges, "non-manifold edges"},
      {misoriented_edges, "edges between inconsistently oriented triangles"},
      {self_intersecting_pairs, "self-intersecting triangle pairs"}};
  for (const auto& [count, what] : defects)
    if (count) s << ", " << count << " " << what;
  return s.str();
}

std::string MeshCheck::holesText() const {
  std::ostringstream s;
  const std::size_t shown = std::min<std::size_t>(holes.size(), 3);
  for (std::size_t h = 0; h < shown; ++h) {
    if (h) s << "; ";
    s << "a hole of " << holes[h].edges << " edges at "
      << format("(%.6g, %.6g, %.6g)", holes[h].first_vertex[0], holes[h].first_vertex[1],
                holes[h].first_vertex[2]);
  }
  if (holes.size() > shown) s << "; and " << holes.size() - shown << " more";
  return s.str();
}

void transformMesh(TriangleMesh& mesh, double scale, const Vec3& r, const Vec3& translate) {
  // R = Rz Ry Rx: the rotation about x is applied first.
  const double cx = std::cos(r[0]), sx = std::sin(r[0]), cy = std::cos(r[1]), sy = std::sin(r[1]),
               cz = std::cos(r[2]), sz = std::sin(r[2]);
  const double R[3][3] = {{cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx},
                          {sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx},
                          {-sy, cy * sx, cy * cx}};
  for (auto& v : mesh.vertices) {
    const Vec3 p{v[0] * scale, v[1] * scale, v[2] * scale};
    for (int a = 0; a < 3; ++a)
      v[a] = R[a][0] * p[0] + R[a][1] * p[1] + R[a][2] * p[2] + translate[a];
  }
}

TriangleMesh makeUvSphere(const Vec3& c, double radius, int segments, int rings) {
  TriangleMesh m;
  const double pi = std::numbers::pi;
  m.vertices.push_back({c[0], c[1], c[2] + radius});  // north pole
  for (int r = 1; r < rings; ++r) {
    const double theta = pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * pi * s / segments;
      m.vertices.push_back({c[0] + radius * std::sin(theta) * std::cos(phi),
                            c[1] + radius * std::sin(theta) * std::sin(phi),
                            c[2] + radius * std::cos(theta)});
    }
  }
  const auto south = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.push_back({c[0], c[1], c[2] - radius});
  auto at = [&](int ring, int s) {  // ring 1 .. rings-1
    return static_cast<std::uint32_t>(1 + (ring - 1) * segments + (s % segments));
  };
  for (int s = 0; s < segments; ++s) {
    m.triangles.push_back({0, at(1, s), at(1, s + 1)});
    m.triangles.push_back({south, at(rings - 1, s + 1), at(rings - 1, s)});
  }
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      m.triangles.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1)});
      m.triangles.push_back({at(r, s), at(r + 1, s + 1), at(r, s + 1)});
    }
  return m;
}

TriangleMesh makeTorus(const Vec3& c, double R, double r, int segments, int tube_segments) {
  TriangleMesh m;
  const double pi = std::numbers::pi;
  for (int s = 0; s < segments; ++s) {
    const double u = 2 * pi * s / segments;
    for (int t = 0; t < tube_segments; ++t) {
      const double v = 2 * pi * t / tube_segments;
      m.vertices.push_back({c[0] + (R + r * std::cos(v)) * std::cos(u),
                            c[1] + (R + r * std::cos(v)) * std::sin(u), c[2] + r * std::sin(v)});
    }
  }
  auto at = [&](int s, int t) {
    return static_cast<std::uint32_t>((s % segments) * tube_segments + (t % tube_segments));
  };
  for (int s = 0; s < segments; ++s)
    for (int t = 0; t < tube_segments; ++t) {
      m.triangles.push_back({at(s, t), at(s + 1, t), at(s + 1, t + 1)});
      m.triangles.push_back({at(s, t), at(s + 1, t + 1), at(s, t + 1)});
    }
  return m;
}

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  auto sub = [](const Vec3& x, const Vec3& y) {
    return Vec3{x[0] - y[0], x[1] - y[1], x[2] - y[2]};
  };
  auto dot = [](const Vec3& x, const Vec3& y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  auto along = [](const Vec3& o, const Vec3& d1, double s, const Vec3& d2, double t) {
    return Vec3{o[0] + s * d1[0] + t * d2[0], o[1] + s * d1[1] + t * d2[1],
                o[2] + s * d1[2] + t * d2[2]};
  };
  const Vec3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return along(a, ab, d1 / (d1 - d3), ac, 0);
  const Vec3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return along(a, ab, 0, ac, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return Vec3{b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2])};
  }
  const double denom = 1.0 / (va + vb + vc);
  return along(a, ab, vb * denom, ac, vc * denom);
}

bool writeAsciiStl(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path);
  if (!out) return false;
  out.precision(17);
  out << "solid scree\n";
  for (const auto& t : mesh.triangles) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = mesh.vertices[t[k]];
      out << "   vertex " << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
    }
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid scree\n";
  return static_cast<bool>(out);
}

}  // namespace scree::geometry
