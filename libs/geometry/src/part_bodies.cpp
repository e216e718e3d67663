// SPDX-License-Identifier: Apache-2.0
// The thinnest connected body of a part, for the pre-flight report: a stake two particles
// across or a fill three particles deep is not resolved, whatever its particle count.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "scree/geometry/scene_builder.h"

namespace scree::geometry {
namespace {

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

ThinnestBody thinnestBody(const std::vector<LatticePoint>& points, double spacing) {
  ThinnestBody out;
  if (points.empty() || !(spacing > 0)) return out;
  // Neighbours: centres within 1.5 spacings (the lattice's face and edge neighbours), found
  // on a grid of cells one reach wide.
  const double reach = 1.5 * spacing;
  auto cell = [&](double v) { return static_cast<long>(std::floor(v / reach)); };
  auto key = [](long i, long j, long k) {
    return (static_cast<std::uint64_t>(i + (1L << 20)) << 42) ^
           (static_cast<std::uint64_t>(j + (1L << 20)) << 21) ^
           static_cast<std::uint64_t>(k + (1L << 20));
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i].position;
    grid[key(cell(p[0]), cell(p[1]), cell(p[2]))].push_back(i);
  }
  // Every later point j of the cells within `cells` of point i's, with their squared distance.
  auto forLaterNear = [&](std::size_t i, long cells, auto&& visit) {
    const auto& p = points[i].position;
    const long ci = cell(p[0]), cj = cell(p[1]), ck = cell(p[2]);
    for (long dk = -cells; dk <= cells; ++dk)
      for (long dj = -cells; dj <= cells; ++dj)
        for (long di = -cells; di <= cells; ++di) {
          const auto it = grid.find(key(ci + di, cj + dj, ck + dk));
          if (it == grid.end()) continue;
          for (const std::size_t j : it->second) {
            if (j <= i) continue;
            const auto& q = points[j].position;
            visit(j, (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                         (p[2] - q[2]) * (p[2] - q[2]));
          }
        }
  };
  std::vector<std::size_t> parent(points.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t i = 0; i < points.size(); ++i)
    forLaterNear(i, 1, [&](std::size_t j, double d2) {
      if (d2 <= reach * reach) parent[findRoot(parent, i)] = findRoot(parent, j);
    });
  // The narrowest gap between different bodies: the closest pair of their particles within 3
  // spacings (two cells of the grid each way); none to look for in a single body.
  std::size_t roots = 0;
  for (std::size_t i = 0; i < points.size(); ++i) roots += findRoot(parent, i) == i;
  const double gap_reach = 3 * spacing * (1 + 1e-9);  // 3 spacings on the lattice included
  double closest2 = gap_reach * gap_reach;
  for (std::size_t i = 0; i < points.size() && roots > 1; ++i) {
    const std::size_t body = findRoot(parent, i);
    forLaterNear(i, 2, [&](std::size_t j, double d2) {
      if (d2 >= closest2 || findRoot(parent, j) == body) return;
      closest2 = d2;
      out.narrowest_gap = std::sqrt(d2) - spacing;
      const auto &p = points[i].position, &q = points[j].position;
      for (int a = 0; a < 3; ++a) out.gap_at[a] = 0.5 * (p[a] + q[a]);
    });
  }
  // Per body: its extent along each of 13 lattice directions (axes, face and body diagonals)
  // and along its own thinnest principal axis (a body tilted off the lattice, as sand in a
  // box on a 45 deg panel), the centres' span plus one spacing; the least of them.
  std::unordered_map<std::size_t, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < points.size(); ++i) members[findRoot(parent, i)].push_back(i);
  out.bodies = members.size();
  out.particles = std::numeric_limits<int>::max();
  std::vector<std::array<double, 3>> dirs;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int c = 0; c <= 1; ++c) {
        if (c == 0 && (b < 0 || (b == 0 && a <= 0))) continue;  // one of each +-pair
        const double n = std::sqrt(static_cast<double>(a * a + b * b + c * c));
        dirs.push_back({a / n, b / n, c / n});
      }
  for (const auto& [root, ids] : members) {
    std::array<double, 3> mean{0, 0, 0};
    for (const std::size_t i : ids)
      for (int a = 0; a < 3; ++a) mean[a] += points[i].position[a];
    for (double& m : mean) m /= static_cast<double>(ids.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const std::size_t i : ids) {
      const Eigen::Vector3d r(points[i].position[0] - mean[0], points[i].position[1] - mean[1],
                              points[i].position[2] - mean[2]);
      cov += r * r.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    std::vector<std::array<double, 3>> body_dirs = dirs;
    const Eigen::Vector3d thin = eig.eigenvectors().col(0);  // smallest eigenvalue first
    body_dirs.push_back({thin[0], thin[1], thin[2]});
    for (const auto& u : body_dirs) {
      double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
      for (const std::size_t i : ids) {
        const auto& p = points[i].position;
        const double s = p[0] * u[0] + p[1] * u[1] + p[2] * u[2];
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
      const double extent = hi - lo + spacing;
      const int n = static_cast<int>(std::floor(extent / spacing + 1e-6));
      if (n < out.particles || (n == out.particles && extent < out.extent)) {
        out.particles = n;
        out.extent = extent;
        out.direction = u;
        out.at = mean;
      }
    }
  }
  return out;
}

}  // namespace scree::geometry
