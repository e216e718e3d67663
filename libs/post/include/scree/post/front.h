// SPDX-License-Identifier: Apache-2.0
#pragma once
// The front of a spreading granular mass: its radius about the initial axis, and when it stops.
//
// A maximum radius is one stray particle's position; a mass percentile is robust to the few
// grains that bounce or roll ahead of the deposit, so the front radius is the radius holding
// kFrontMassFraction (99.5 %) of the sand mass. Each particle's mass is counted out to its
// outer face, r + dp/2, so that for the initial column the front matches R_i (which is also
// measured to the outer face) to within the percentile's shortfall.
#include <span>
#include <vector>

#include "scree/post/sand.h"

namespace scree::post {

inline constexpr double kFrontMassFraction = 0.995;

// The smallest radius r (over particle centres) such that the sand with distance <= r from
// `axis` holds at least `fraction` of the total sand mass. fraction in (0, 1]. Throws Error
// for no sand, zero total mass or a fraction outside (0, 1].
double massPercentileRadius(const SandPoints& sand, const VerticalAxis& axis, double fraction);

// massPercentileRadius(sand, axis, kFrontMassFraction) + dp / 2, m.
double frontRadius(const SandPoints& sand, const VerticalAxis& axis, double particle_spacing);

struct FrontSample {
  double time = 0;    // s
  double radius = 0;  // m
};

// Index of the first sample after which the front stays within `tolerance` of its last value
// (for every later sample |R - R_last| <= tolerance). The column collapse uses tolerance
// 0.5 dp: the front has stopped once it no longer moves by half a particle. Throws Error for
// an empty series.
std::size_t stopIndex(std::span<const FrontSample> front, double tolerance);

}  // namespace scree::post
