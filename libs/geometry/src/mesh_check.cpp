// SPDX-License-Identifier: Apache-2.0
// Mesh checks and repairs. Edge counting (holes, non-manifold and misoriented edges),
// duplicates and degenerate faces in plain code; self-intersections and the orientation
// repair with CGAL Polygon Mesh Processing. The second (and last) CGAL translation unit.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

#include "scree/geometry/mesh.h"

namespace scree::geometry {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
using Soup = std::vector<std::vector<std::size_t>>;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

bool degenerate(const TriangleMesh& m, const std::array<std::uint32_t, 3>& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Vec3 n =
      cross(sub(m.vertices[t[1]], m.vertices[t[0]]), sub(m.vertices[t[2]], m.vertices[t[0]]));
  return dot(n, n) == 0;
}

std::array<std::uint32_t, 3> sortedCorners(std::array<std::uint32_t, 3> t) {
  std::sort(t.begin(), t.end());
  return t;
}

// Vertex indices with exact duplicates mapped to their first copy.
std::vector<std::uint32_t> firstCopies(const TriangleMesh& m, std::size_t& duplicates) {
  std::map<Vec3, std::uint32_t> seen;
  std::vector<std::uint32_t> to(m.vertices.size());
  duplicates = 0;
  for (std::uint32_t v = 0; v < m.vertices.size(); ++v) {
    const auto [it, fresh] = seen.emplace(m.vertices[v], v);
    to[v] = it->second;
    if (!fresh) ++duplicates;
  }
  return to;
}

std::size_t selfIntersections(const TriangleMesh& m) {
  // PMP works on a polygon mesh: orient a copy of the soup (which also splits non-manifold
  // vertices) so that it converts, then look for crossing pairs.
  std::vector<Point> points;
  points.reserve(m.vertices.size());
  for (const auto& v : m.vertices) points.emplace_back(v[0], v[1], v[2]);
  Soup soup;
  for (const auto& t : m.triangles)
    if (!degenerate(m, t)) soup.push_back({t[0], t[1], t[2]});
  PMP::orient_polygon_soup(points, soup);
  Surface surface;
  PMP::polygon_soup_to_polygon_mesh(points, soup, surface);
  std::vector<std::pair<Surface::Face_index, Surface::Face_index>> pairs;
  PMP::self_intersections(surface, std::back_inserter(pairs));
  return pairs.size();
}

}  // namespace

MeshCheck checkMesh(const TriangleMesh& m) {
  MeshCheck c;
  c.vertices = m.vertices.size();
  c.triangles = m.triangles.size();
  if (!m.vertices.empty()) c.box_min = c.box_max = m.vertices[0];
  for (const auto& v : m.vertices)
    for (int a = 0; a < 3; ++a) {
      c.box_min[a] = std::min(c.box_min[a], v[a]);
      c.box_max[a] = std::max(c.box_max[a], v[a]);
    }
  const auto first = firstCopies(m, c.duplicate_vertices);

  // Edges over the vertices as placed (duplicates merged), so that a mesh whose faces arrive
  // unshared is judged by its shape.
  struct EdgeUse {
    int forward = 0, backward = 0;  // uses as (low -> high) and (high -> low)
  };
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  std::map<std::array<std::uint32_t, 3>, int> faces;
  // Shells: the mesh's connected pieces, triangles joined through their (merged) vertices.
  std::vector<std::uint32_t> piece(m.vertices.size());
  std::iota(piece.begin(), piece.end(), std::uint32_t{0});
  auto root = [&](std::uint32_t v) {
    while (piece[v] != v) v = piece[v] = piece[piece[v]];
    return v;
  };
  std::vector<bool> used(m.vertices.size(), false);
  for (const auto& raw : m.triangles) {
    const std::array<std::uint32_t, 3> t{first[raw[0]], first[raw[1]], first[raw[2]]};
    if (degenerate(m, t)) {
      ++c.degenerate_triangles;
      continue;
    }
    if (faces[sortedCorners(t)]++ > 0) {
      ++c.duplicate_triangles;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      auto& use = edges[(static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b)];
      (a < b ? use.forward : use.backward)++;
    }
    const Vec3 &p = m.vertices[t[0]], &q = m.vertices[t[1]], &r = m.vertices[t[2]];
    c.signed_volume += dot(p, cross(q, r)) / 6.0;
    for (int k = 0; k < 3; ++k) used[t[k]] = true;
    piece[root(t[0])] = root(t[1]);
    piece[root(t[1])] = root(t[2]);
  }
  for (std::uint32_t v = 0; v < piece.size(); ++v) c.shells += used[v] && root(v) == v;
  // Boundary edges (used once) form the holes' rims: chain them into loops.
  std::unordered_multimap<std::uint32_t, std::uint32_t> rim;
  for (const auto& [key, use] : edges) {
    const int uses = use.forward + use.backward;
    if (uses > 2) ++c.non_manifold_edges;
    if (uses == 2 && use.forward != 1) ++c.misoriented_edges;
    if (uses == 1) {
      const auto a = static_cast<std::uint32_t>(key >> 32), b = static_cast<std::uint32_t>(key);
      rim.emplace(a, b);
      rim.emplace(b, a);
    }
  }
  while (!rim.empty()) {
    BoundaryLoop loop;
    const std::uint32_t start = rim.begin()->first;
    loop.first_vertex = m.vertices[start];
    std::uint32_t at = start;
    for (;;) {
      const auto next = rim.find(at);
      if (next == rim.end()) break;
      const std::uint32_t to = next->second;
      rim.erase(next);
      // Remove the reverse half too.
      for (auto [it, end] = rim.equal_range(to); it != end; ++it)
        if (it->second == at) {
          rim.erase(it);
          break;
        }
      ++loop.edges;
      at = to;
      if (at == start) break;
    }
    c.holes.push_back(loop);
  }
  std::sort(c.holes.begin(), c.holes.end(),
            [](const BoundaryLoop& a, const BoundaryLoop& b) { return a.edges > b.edges; });
  if (!m.triangles.empty()) c.self_intersecting_pairs = selfIntersections(m);
  return c;
}

std::vector<std::string> repairMesh(TriangleMesh& m) {
  std::vector<std::string> changes;
  std::size_t duplicate_vertices = 0;
  const auto first = firstCopies(m, duplicate_vertices);
  std::size_t degenerate_count = 0, duplicate_count = 0, internal_count = 0;
  // Copies of each face by orientation: a face that comes in both orientations is the
  // contact of two touching bodies (each bounds its own side), inside their union: every
  // copy goes. Copies of one orientation are duplicates: one stays.
  auto positive = [](const std::array<std::uint32_t, 3>& t) {
    const int k = t[0] < t[1] ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);  // smallest
    return t[(k + 1) % 3] < t[(k + 2) % 3];
  };
  std::map<std::array<std::uint32_t, 3>, std::array<int, 2>> copies;  // [negative, positive]
  for (const auto& raw : m.triangles) {
    const std::array<std::uint32_t, 3> t{first[raw[0]], first[raw[1]], first[raw[2]]};
    if (!degenerate(m, t)) ++copies[sortedCorners(t)][positive(t) ? 1 : 0];
  }
  std::map<std::array<std::uint32_t, 3>, int> faces;
  std::vector<std::array<std::uint32_t, 3>> kept;
  for (const auto& raw : m.triangles) {
    const std::array<std::uint32_t, 3> t{first[raw[0]], first[raw[1]], first[raw[2]]};
    if (degenerate(m, t)) {
      ++degenerate_count;
      continue;
    }
    const auto& c = copies[sortedCorners(t)];
    if (c[0] > 0 && c[1] > 0) {
      ++internal_count;
    } else if (faces[sortedCorners(t)]++ > 0) {
      ++duplicate_count;
    } else {
      kept.push_back(t);
    }
  }
  if (internal_count)
    changes.push_back("removed " + std::to_string(internal_count) +
                      " triangles where touching bodies meet face to face (inside their union)");
  if (duplicate_vertices)
    changes.push_back("merged " + std::to_string(duplicate_vertices) + " duplicate vertices");
  if (degenerate_count)
    changes.push_back("removed " + std::to_string(degenerate_count) + " degenerate triangles");
  if (duplicate_count)
    changes.push_back("removed " + std::to_string(duplicate_count) + " duplicate triangles");

  // Orientation: CGAL makes the soup consistently oriented where it can (it duplicates
  // vertices on non-manifold edges to do so); a closed result is turned outward.
  std::vector<Point> points;
  for (const auto& v : m.vertices) points.emplace_back(v[0], v[1], v[2]);
  Soup soup;
  for (const auto& t : kept) soup.push_back({t[0], t[1], t[2]});
  const Soup before = soup;
  PMP::orient_polygon_soup(points, soup);
  Surface surface;
  PMP::polygon_soup_to_polygon_mesh(points, soup, surface);
  bool turned_outward = false;
  if (CGAL::is_closed(surface) && !PMP::is_outward_oriented(surface)) {
    PMP::reverse_face_orientations(surface);
    turned_outward = true;
  }
  std::size_t flipped = 0;
  if (soup.size() == before.size())
    for (std::size_t f = 0; f < soup.size(); ++f)
      if (soup[f] != before[f]) ++flipped;
  if (flipped) changes.push_back("reoriented " + std::to_string(flipped) + " triangles");
  if (turned_outward) changes.push_back("turned the closed mesh's normals outward");

  TriangleMesh out;
  std::unordered_map<std::uint32_t, std::uint32_t> index;
  for (const auto v : surface.vertices()) {
    const Point& p = surface.point(v);
    index[static_cast<std::uint32_t>(v.idx())] = static_cast<std::uint32_t>(out.vertices.size());
    out.vertices.push_back({p.x(), p.y(), p.z()});
  }
  for (const auto f : surface.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(surface.halfedge(f), surface))
      if (k < 3) t[k++] = index[static_cast<std::uint32_t>(v.idx())];
    out.triangles.push_back(t);
  }
  m = std::move(out);
  return changes;
}

}  // namespace scree::geometry
