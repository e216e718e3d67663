// SPDX-License-Identifier: Apache-2.0
// Inside/outside and closest-point queries on a CGAL AABB tree. This is one of the two CGAL
// translation units of libs/geometry (with mesh_check.cpp): each costs ~14 s and 1 GB to
// compile, so nothing CGAL leaks into headers.
#include "scree/geometry/mesh_query.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace scree::geometry {
namespace {

// Where the line through p along `axis` crosses triangle (a, b, c), from its 2-D barycentric
// coordinates in the plane of the two other axes, in plain arithmetic (no CGAL
// construction): the crossing's coordinate along axis in x. A triangle seen edge-on, or one
// the line misses (beyond a round-off slack), is no crossing.
// (Vertices as Vec3 or CGAL points: both index their coordinates with [].)
template <class Point>
bool axisLineCrossing(const Vec3& p, int axis, const Point& a, const Point& b, const Point& c,
                      double& x) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double det = (b[u] - a[u]) * (c[v] - a[v]) - (c[u] - a[u]) * (b[v] - a[v]);
  if (det == 0) return false;
  const double pu = p[u] - a[u], pv = p[v] - a[v];
  const double l1 = (pu * (c[v] - a[v]) - (c[u] - a[u]) * pv) / det;
  const double l2 = ((b[u] - a[u]) * pv - pu * (b[v] - a[v])) / det;
  const double l0 = 1.0 - l1 - l2;
  constexpr double kSlack = 1e-12;
  if (l0 < -kSlack || l1 < -kSlack || l2 < -kSlack) return false;
  x = l0 * a[axis] + l1 * b[axis] + l2 * c[axis];
  return true;
}

// Plain double arithmetic: the AABB traversal is the hot loop, and the ray vote (not exact
// predicates) is what makes the inside test robust.
using Kernel = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 unit(const Vec3& a) {
  const double n = norm(a);
  return n > 0 ? Vec3{a[0] / n, a[1] / n, a[2] / n} : Vec3{0, 0, 0};
}
std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

}  // namespace

struct MeshQuery::Impl {
  TriangleMesh mesh;
  Triangles triangles;                    // the non-degenerate ones, in the tree
  std::vector<std::uint32_t> mesh_index;  // triangles[i] is mesh.triangles[mesh_index[i]]
  Tree tree;
  std::vector<Vec3> face_normal;                        // unit, per mesh triangle
  std::vector<Vec3> vertex_normal;                      // angle-weighted sum of the faces' normals
  std::unordered_map<std::uint64_t, Vec3> edge_normal;  // sum of the two faces' normals
  std::unordered_map<std::uint64_t, int> edge_uses;     // 1 on the rim of an open surface
  std::vector<char> rim_vertex;
  Vec3 lo{}, hi{};
  double merge_tolerance = 0;
  // A coarse grid over the box: cells no triangle's box touches hold no surface, so every
  // point in one is inside or outside alike (the answer of the cell's centre): inside()
  // answers those points at once and casts rays only near the surface.
  static constexpr int kCellsPerAxis = 64;
  enum CellState : std::int8_t { kUnknown = 0, kOutside = 1, kInside = 2 };
  std::vector<std::int8_t> cells;
  // The triangles (indices into `triangles`) whose box, grown by a cell's hundredth, touches
  // each cell, in compressed rows: those of cell c are cell_triangles[cell_first[c] ..
  // cell_first[c + 1]).
  std::vector<std::uint32_t> cell_first, cell_triangles;
  Vec3 cell_size{};
  void buildCellGrid(const MeshQuery& query);
  // Parity vote of the segment from p along +axis to the nearest cell of known state (or out
  // of the box): true if it says inside.
  bool segmentSaysInside(const Vec3& p, int axis, std::vector<double>& t) const;
  int cellIndex(double x, int axis) const {
    const int i = static_cast<int>((x - lo[axis]) / cell_size[axis]);
    return std::clamp(i, 0, kCellsPerAxis - 1);
  }
  std::size_t flat(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * kCellsPerAxis + j) * kCellsPerAxis + i;
  }
};

void MeshQuery::Impl::buildCellGrid(const MeshQuery& query) {
  constexpr int n = kCellsPerAxis;
  for (int a = 0; a < 3; ++a) cell_size[a] = std::max((hi[a] - lo[a]) / n, 1e-300);
  std::vector<char> touched(static_cast<std::size_t>(n) * n * n, 0);
  cell_first.assign(touched.size() + 1, 0);
  // Two passes over the triangles' cell boxes: count per cell, then fill the rows.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::uint32_t ti = 0; ti < triangles.size(); ++ti) {
      const auto& t = triangles[ti];
      int from[3], to[3];
      for (int a = 0; a < 3; ++a) {
        const double tlo = std::min({t[0][a], t[1][a], t[2][a]});
        const double thi = std::max({t[0][a], t[1][a], t[2][a]});
        // Grown by a cell's hundredth: a face lying on a cell boundary touches both cells.
        from[a] = cellIndex(tlo - 0.01 * cell_size[a], a);
        to[a] = cellIndex(thi + 0.01 * cell_size[a], a);
      }
      for (int k = from[2]; k <= to[2]; ++k)
        for (int j = from[1]; j <= to[1]; ++j)
          for (int i = from[0]; i <= to[0]; ++i) {
            const std::size_t c = flat(i, j, k);
            touched[c] = 1;
            if (pass == 0)
              ++cell_first[c + 1];
            else
              cell_triangles[cell_first[c]++] = ti;
          }
    }
    if (pass == 0) {
      for (std::size_t c = 0; c < touched.size(); ++c) cell_first[c + 1] += cell_first[c];
      cell_triangles.resize(cell_first.back());
    } else {
      // Each row's start was advanced to its end: shift back by one row.
      for (std::size_t c = touched.size(); c > 0; --c) cell_first[c] = cell_first[c - 1];
      cell_first[0] = 0;
    }
  }
  // Cell centres classified by the crossings of the grid lines along x, y and z through
  // them (a line with an odd count abstains); a cell is known only if no vote disagrees.
  std::vector<std::int8_t> inside_votes(touched.size(), 0), votes(touched.size(), 0);
  std::vector<double> crossings;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int iv = 0; iv < n; ++iv)
      for (int iu = 0; iu < n; ++iu) {
        Vec3 origin{};
        origin[u] = lo[u] + (iu + 0.5) * cell_size[u];
        origin[v] = lo[v] + (iv + 0.5) * cell_size[v];
        query.lineCrossings(origin, axis, crossings);
        if (crossings.size() % 2) continue;
        std::size_t passed = 0;
        for (int ia = 0; ia < n; ++ia) {
          const double x = lo[axis] + (ia + 0.5) * cell_size[axis];
          while (passed < crossings.size() && crossings[passed] < x) ++passed;
          int idx[3];
          idx[axis] = ia;
          idx[u] = iu;
          idx[v] = iv;
          const std::size_t c = flat(idx[0], idx[1], idx[2]);
          ++votes[c];
          inside_votes[c] = static_cast<std::int8_t>(inside_votes[c] + passed % 2);
        }
      }
  }
  cells.assign(touched.size(), kUnknown);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (touched[c] || votes[c] < 2) continue;
    if (inside_votes[c] == votes[c]) cells[c] = kInside;
    if (inside_votes[c] == 0) cells[c] = kOutside;
  }
}

MeshQuery::MeshQuery(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.mesh = mesh;
  m.face_normal.resize(mesh.triangles.size());
  m.vertex_normal.assign(mesh.vertices.size(), {0, 0, 0});
  m.lo = m.hi = mesh.vertices.empty() ? Vec3{0, 0, 0} : mesh.vertices[0];
  for (const auto& v : mesh.vertices)
    for (int a = 0; a < 3; ++a) {
      m.lo[a] = std::min(m.lo[a], v[a]);
      m.hi[a] = std::max(m.hi[a], v[a]);
    }
  m.merge_tolerance = 1e-12 * std::max(1.0, norm(sub(m.hi, m.lo)));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    const Vec3 n = cross(sub(b, a), sub(c, a));
    m.face_normal[t] = unit(n);
    if (norm(n) == 0) continue;
    m.triangles.emplace_back(Kernel::Point_3(a[0], a[1], a[2]), Kernel::Point_3(b[0], b[1], b[2]),
                             Kernel::Point_3(c[0], c[1], c[2]));
    m.mesh_index.push_back(static_cast<std::uint32_t>(t));
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.vertices[tri[k]];
      const Vec3 e1 = unit(sub(mesh.vertices[tri[(k + 1) % 3]], p));
      const Vec3 e2 = unit(sub(mesh.vertices[tri[(k + 2) % 3]], p));
      const double angle = std::acos(std::clamp(dot(e1, e2), -1.0, 1.0));
      for (int q = 0; q < 3; ++q) m.vertex_normal[tri[k]][q] += angle * m.face_normal[t][q];
      Vec3& en = m.edge_normal[edgeKey(tri[k], tri[(k + 1) % 3])];
      for (int q = 0; q < 3; ++q) en[q] += m.face_normal[t][q];
      ++m.edge_uses[edgeKey(tri[k], tri[(k + 1) % 3])];
    }
  }
  m.rim_vertex.assign(mesh.vertices.size(), 0);
  for (const auto& [key, uses] : m.edge_uses)
    if (uses == 1) m.rim_vertex[key >> 32] = m.rim_vertex[key & 0xffffffffu] = 1;
  m.tree.insert(m.triangles.cbegin(), m.triangles.cend());
  m.tree.build();
  m.tree.accelerate_distance_queries();
  m.buildCellGrid(*this);
}

MeshQuery::~MeshQuery() = default;

const TriangleMesh& MeshQuery::mesh() const { return impl_->mesh; }

bool MeshQuery::Impl::segmentSaysInside(const Vec3& p, int axis, std::vector<double>& t) const {
  int idx[3] = {cellIndex(p[0], 0), cellIndex(p[1], 1), cellIndex(p[2], 2)};
  t.clear();
  bool end_inside = false;
  double end = 0;
  for (;; ++idx[axis]) {
    if (idx[axis] == kCellsPerAxis) {
      end = std::numeric_limits<double>::infinity();  // out of the box: outside
      break;
    }
    const std::size_t c = flat(idx[0], idx[1], idx[2]);
    if (cells[c] != kUnknown) {
      end_inside = cells[c] == kInside;
      end = lo[axis] + (idx[axis] + 0.5) * cell_size[axis];  // the known cell's centre
      break;
    }
    for (std::uint32_t r = cell_first[c]; r < cell_first[c + 1]; ++r) {
      const auto& tri = triangles[cell_triangles[r]];
      double x = 0;
      if (!axisLineCrossing(p, axis, tri[0], tri[1], tri[2], x)) continue;
      // Counted in the one cell that holds the crossing (a triangle is listed in every cell
      // its box touches), and only ahead of p.
      if (x <= p[axis] || cellIndex(x, axis) != idx[axis]) continue;
      t.push_back(x);
    }
  }
  std::sort(t.begin(), t.end());
  // A line through an edge shared by two triangles meets both at one place: one crossing.
  std::size_t crossings = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] < end && (i == 0 || t[i] - t[i - 1] > merge_tolerance)) ++crossings;
  return end_inside != (crossings % 2 == 1);
}

bool MeshQuery::inside(const Vec3& p) const {
  if (impl_->triangles.empty()) return false;
  const Impl& m = *impl_;
  for (int a = 0; a < 3; ++a)
    if (p[a] < m.lo[a] || p[a] > m.hi[a]) return false;
  const std::int8_t cell =
      m.cells[m.flat(m.cellIndex(p[0], 0), m.cellIndex(p[1], 1), m.cellIndex(p[2], 2))];
  if (cell != Impl::kUnknown) return cell == Impl::kInside;
  // Near the surface: a vote of three segments from p along +x, +y and +z, each to the first
  // cell of known state on its way, counting the crossings of the triangles listed in the
  // cells it passes (a few per cell, where a ray down the AABB tree visits many nodes); the
  // parity of the crossings against the known cell's state is the segment's answer. A small
  // hole or a crack flips at most the segment that passes it, and the two others outvote it.
  thread_local std::vector<double> t;
  int yes = 0;
  for (int axis = 0; axis < 3; ++axis) {
    yes += m.segmentSaysInside(p, axis, t) ? 1 : 0;
    if (yes == 2) return true;
    if (yes == 0 && axis == 1) return false;
  }
  return yes >= 2;
}

ClosestPoint MeshQuery::closest(const Vec3& p) const {
  const Impl& m = *impl_;
  if (m.triangles.empty()) return {};
  const auto [q, it] = m.tree.closest_point_and_primitive(Kernel::Point_3(p[0], p[1], p[2]));
  const std::uint32_t t = m.mesh_index[static_cast<std::size_t>(it - m.triangles.cbegin())];
  return describeClosest(p, {q.x(), q.y(), q.z()}, t);
}

ClosestPoint MeshQuery::describeClosest(const Vec3& p, const Vec3& point, std::uint32_t t) const {
  const Impl& m = *impl_;
  ClosestPoint out;
  out.point = point;
  out.distance = norm(sub(p, out.point));
  out.triangle = t;
  // Which feature the closest point lies on, from its barycentric coordinates.
  const auto& tri = m.mesh.triangles[t];
  const Vec3 &a = m.mesh.vertices[tri[0]], &b = m.mesh.vertices[tri[1]],
             &c = m.mesh.vertices[tri[2]];
  const Vec3 n = cross(sub(b, a), sub(c, a));
  const double area2 = dot(n, n);
  double bary[3] = {dot(cross(sub(b, out.point), sub(c, out.point)), n) / area2,
                    dot(cross(sub(c, out.point), sub(a, out.point)), n) / area2, 0.0};
  bary[2] = 1.0 - bary[0] - bary[1];
  constexpr double kOnFeature = 1e-9;
  int zeros = 0, nonzero_vertex = 0, zero_vertex = 0;
  for (int k = 0; k < 3; ++k) {
    if (bary[k] < kOnFeature) {
      ++zeros;
      zero_vertex = k;
    } else {
      nonzero_vertex = k;
    }
  }
  if (zeros >= 2) {
    out.pseudo_normal = unit(m.vertex_normal[tri[nonzero_vertex]]);
    out.on_rim = m.rim_vertex[tri[nonzero_vertex]] != 0;
  } else if (zeros == 1) {
    const std::uint64_t edge = edgeKey(tri[(zero_vertex + 1) % 3], tri[(zero_vertex + 2) % 3]);
    const auto found = m.edge_normal.find(edge);
    out.pseudo_normal = found != m.edge_normal.end() ? unit(found->second) : m.face_normal[t];
    const auto uses = m.edge_uses.find(edge);
    out.on_rim = uses != m.edge_uses.end() && uses->second == 1;
  } else {
    out.pseudo_normal = m.face_normal[t];
  }
  if (norm(out.pseudo_normal) == 0) out.pseudo_normal = m.face_normal[t];
  return out;
}

void MeshQuery::lineCrossings(const Vec3& origin, int axis, std::vector<double>& t) const {
  const Impl& m = *impl_;
  t.clear();
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  if (origin[u] < m.lo[u] || origin[u] > m.hi[u] || origin[v] < m.lo[v] || origin[v] > m.hi[v])
    return;
  Vec3 from = origin, to = origin;
  from[axis] = m.lo[axis] - 1.0 - std::abs(m.lo[axis]);
  to[axis] = m.hi[axis] + 1.0 + std::abs(m.hi[axis]);
  const Kernel::Segment_3 segment(Kernel::Point_3(from[0], from[1], from[2]),
                                  Kernel::Point_3(to[0], to[1], to[2]));
  std::vector<Triangles::const_iterator> hits;
  m.tree.all_intersected_primitives(segment, std::back_inserter(hits));
  for (const auto it : hits) {
    const auto& tri =
        m.mesh.triangles[m.mesh_index[static_cast<std::size_t>(it - m.triangles.cbegin())]];
    const Vec3 &a = m.mesh.vertices[tri[0]], &b = m.mesh.vertices[tri[1]],
               &c = m.mesh.vertices[tri[2]];
    double x = 0;
    if (!axisLineCrossing(origin, axis, a, b, c, x)) continue;
    t.push_back(x - origin[axis]);
  }
  std::sort(t.begin(), t.end());
  // A line through an edge shared by two triangles meets both at one place: one crossing.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (kept == 0 || t[i] - t[kept - 1] > m.merge_tolerance) t[kept++] = t[i];
  t.resize(kept);
}

}  // namespace scree::geometry
