// SPDX-License-Identifier: Apache-2.0
#pragma once
// The sand particles of a frame, copied out of the particle set into plain arrays so every
// metric (front, profile, heights) reads the same few numbers and ignores the walls.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scree/core/particle_set.h"

namespace scree::post {

// Sand (kind 0) particles only; SI units.
struct SandPoints {
  std::vector<double> x, y, z;   // particle centres, m
  std::vector<double> mass;      // kg
  std::vector<double> speed;     // |velocity|, m/s (zero where the set has no velocity field)
  std::vector<std::int32_t> id;  // the particles' ids (empty where the set has no id field)
  std::size_t size() const { return x.size(); }
  double totalMass() const;  // kg
};

// Copies the sand of `set`. Needs the position, mass and kind fields; throws Error naming the
// missing field otherwise. `where` (a file name, say) is put in front of the message.
SandPoints sandPoints(const ParticleSet& set, const std::string& where = {});

// A vertical line x = x0, y = y0: the axis of an axisymmetric scene.
struct VerticalAxis {
  double x = 0;  // m
  double y = 0;  // m
};

// The vertical axis through the sand's centre of mass in x and y.
VerticalAxis massCentreAxis(const SandPoints& sand);

// Horizontal distance of each sand particle's centre from `axis`, m.
std::vector<double> radialDistances(const SandPoints& sand, const VerticalAxis& axis);

}  // namespace scree::post
