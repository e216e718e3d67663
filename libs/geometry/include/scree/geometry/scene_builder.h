// SPDX-License-Identifier: Apache-2.0
#pragma once
// Turns the geometry sections of a case (fills: and walls:) into particles on the scene's
// lattice: sand inside each fill, staggered layers of boundary particles on the solid side
// of each wall, with the outward normal and the wall's id.
#include <string>
#include <vector>

#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"

namespace scree {
class ConfigNode;
}

namespace scree::geometry {

struct PartSummary {
  std::string name;
  std::string kind;  // "fill" or "wall"
  std::size_t particles = 0;
  double mass = 0;  // kg
};

struct BuiltScene {
  ParticleSet particles;
  std::vector<PartSummary> parts;
  double fill_top = 0;  // highest fill particle + dp/2, m
  double fill_bottom = 0;
};

// Reads `fills:` and `walls:` of the case, and `domain:` if given (otherwise the domain is the
// particles' box grown by `domain_margin`). Updates params: wall_names, max_height, domain.
BuiltScene buildScene(const ConfigNode& root, RunParameters& params);

}  // namespace scree::geometry
