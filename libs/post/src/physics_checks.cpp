// SPDX-License-Identifier: Apache-2.0
#include "scree/post/physics_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>
#include <vector>

#include "scree/core/error.h"

namespace scree::post {

namespace {
double norm(const std::array<double, 3>& g) {
  return std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
}
}  // namespace

SandEnergy sandEnergy(const SandPoints& sand, const std::array<double, 3>& g) {
  SandEnergy e;
  for (std::size_t i = 0; i < sand.size(); ++i) {
    e.kinetic += 0.5 * sand.mass[i] * sand.speed[i] * sand.speed[i];
    e.potential -= sand.mass[i] * (g[0] * sand.x[i] + g[1] * sand.y[i] + g[2] * sand.z[i]);
  }
  return e;
}

double extentAlong(const SandPoints& sand, const std::array<double, 3>& g) {
  const double gm = norm(g);
  if (sand.size() == 0 || gm == 0) return 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < sand.size(); ++i) {
    const double s = (g[0] * sand.x[i] + g[1] * sand.y[i] + g[2] * sand.z[i]) / gm;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return hi - lo;
}

std::int64_t closePairs(const SandPoints& sand, double distance) {
  if (!(distance > 0)) throw Error("closePairs: the distance must be positive");
  using Cell = std::tuple<std::int64_t, std::int64_t, std::int64_t>;
  const std::size_t n = sand.size();
  std::vector<Cell> cell(n);
  for (std::size_t i = 0; i < n; ++i)
    cell[i] = {static_cast<std::int64_t>(std::floor(sand.x[i] / distance)),
               static_cast<std::int64_t>(std::floor(sand.y[i] / distance)),
               static_cast<std::int64_t>(std::floor(sand.z[i] / distance))};
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::tie(cell[a], a) < std::tie(cell[b], b);
  });
  std::vector<Cell> sorted(n);
  for (std::size_t k = 0; k < n; ++k) sorted[k] = cell[order[k]];
  const double d2 = distance * distance;
  std::int64_t pairs = 0;
  // Each pair once: from the one earlier in the cell order.
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t i = order[a];
    const auto [cx, cy, cz] = sorted[a];
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const Cell c{cx + dx, cy + dy, cz + dz};
          const auto range = std::equal_range(sorted.begin(), sorted.end(), c);
          for (auto it = range.first; it != range.second; ++it) {
            const auto b = static_cast<std::size_t>(it - sorted.begin());
            if (b <= a) continue;
            const std::size_t j = order[b];
            const double ex = sand.x[i] - sand.x[j], ey = sand.y[i] - sand.y[j],
                         ez = sand.z[i] - sand.z[j];
            if (ex * ex + ey * ey + ez * ez < d2) ++pairs;
          }
        }
  }
  return pairs;
}

PhysicsChecks::PhysicsChecks(const std::array<double, 3>& gravity, double particle_spacing)
    : gravity_(gravity), dp_(particle_spacing) {
  if (!(dp_ > 0)) throw Error("PhysicsChecks: the particle spacing must be positive");
}

PhysicsChecks::News PhysicsChecks::addFrame(double time, const SandPoints& sand) {
  const bool gained_before = result_.energyGained(), clumped_before = result_.clumped();
  double e = sandEnergy(sand, gravity_).total();
  if (sand.id.size() == sand.size()) {
    // Sand that left since the last frame keeps the energy it had there.
    std::unordered_map<std::int32_t, double> now;
    now.reserve(sand.size());
    for (std::size_t i = 0; i < sand.size(); ++i)
      now[sand.id[i]] =
          sand.mass[i] *
          (0.5 * sand.speed[i] * sand.speed[i] -
           (gravity_[0] * sand.x[i] + gravity_[1] * sand.y[i] + gravity_[2] * sand.z[i]));
    for (const auto& [id, energy] : last_energy_)
      if (!now.contains(id)) left_energy_ += energy;
    last_energy_ = std::move(now);
    e += left_energy_;
  }
  if (!started_) {
    started_ = true;
    energy0_ = e;
    scale_ = sand.totalMass() * norm(gravity_) * std::max(extentAlong(sand, gravity_), dp_);
    result_.energy_gain_time = time;
    result_.close_pairs_time = time;
  }
  last_gain_ = scale_ > 0 ? (e - energy0_) / scale_ : 0.0;
  if (last_gain_ > result_.energy_gain) {
    result_.energy_gain = last_gain_;
    result_.energy_gain_time = time;
  }
  last_pairs_ = closePairs(sand, kClumpDistance * dp_);
  if (last_pairs_ > result_.close_pairs) {
    result_.close_pairs = last_pairs_;
    result_.close_pairs_time = time;
  }
  return {result_.energyGained() && !gained_before, result_.clumped() && !clumped_before};
}

}  // namespace scree::post
