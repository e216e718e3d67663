// SPDX-License-Identifier: Apache-2.0
#pragma once
// Nearest-point distances among lattice points on a hash grid: sphprep's removal of sand
// inside wall layers and the geometry tests' gap checks.
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "scree/geometry/primitives.h"

namespace scree::geometry {

// Distance from p to the nearest of `points`, on a hash grid of cell size `cell`: exact
// when the nearest is within `cell`, else at least `cell` (returns 2 cell when none is).
class NearestPoints {
 public:
  NearestPoints(const std::vector<LatticePoint>& points, double cell) : cell_(cell) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      positions_.push_back(points[i].position);
      cells_[key(cellOf(points[i].position))].push_back(i);
    }
  }
  // Nearest distance, searched within one cell around p (returns cell*2 if none).
  double distance(const Vec3& p) const {
    const auto c = cellOf(p);
    double best = 2 * cell_;
    for (long dk = -1; dk <= 1; ++dk)
      for (long dj = -1; dj <= 1; ++dj)
        for (long di = -1; di <= 1; ++di) {
          const auto found = cells_.find(key({c[0] + di, c[1] + dj, c[2] + dk}));
          if (found == cells_.end()) continue;
          for (const std::size_t i : found->second) {
            const Vec3& q = positions_[i];
            best = std::min(
                best, std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                (p[2] - q[2]) * (p[2] - q[2])));
          }
        }
    return best;
  }

 private:
  std::array<long, 3> cellOf(const Vec3& p) const {
    return {static_cast<long>(std::floor(p[0] / cell_)),
            static_cast<long>(std::floor(p[1] / cell_)),
            static_cast<long>(std::floor(p[2] / cell_))};
  }
  static std::uint64_t key(const std::array<long, 3>& c) {
    return (static_cast<std::uint64_t>(c[0] + (1L << 20)) << 42) ^
           (static_cast<std::uint64_t>(c[1] + (1L << 20)) << 21) ^
           static_cast<std::uint64_t>(c[2] + (1L << 20));
  }
  double cell_;
  std::vector<Vec3> positions_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

}  // namespace scree::geometry
