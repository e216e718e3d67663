// SPDX-License-Identifier: Apache-2.0
#pragma once
// Primitive shapes on the scene lattice (points at (i + 1/2) dp on every axis, so a fill
// resting on a wall surface at z = 0 starts at dp/2 and the first wall layer sits at -dp/2).
#include <array>
#include <vector>

namespace scree {
class ConfigNode;
}

namespace scree::geometry {

struct LatticePoint {
  std::array<double, 3> position{};
  std::array<double, 3> normal{};  // outward from the solid, for walls; zero for sand
};

// Sand inside a `box` (min, max) or an upright `cylinder` (center of the base, radius, height).
std::vector<LatticePoint> fillPoints(const ConfigNode& fill, double dp);

// Boundary particles of a wall, `layers` deep on the solid side:
//   floor     level, center, radius: a horizontal disk, solid below (layers staggered by dp/2)
//   open_box  min, max: the inside of a box open at the top, solid outside
//   cylinder  center of the base, radius, height: an upright solid cylinder (an obstacle)
std::vector<LatticePoint> wallPoints(const ConfigNode& wall, double dp, int layers);

}  // namespace scree::geometry
