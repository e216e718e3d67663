// SPDX-License-Identifier: Apache-2.0
#pragma once
// Heights of a deposit: its azimuthally averaged radial profile, and its height near the axis.
#include <vector>

#include "scree/post/sand.h"

namespace scree::post {

struct ProfileBin {
  double radius = 0;  // centre of the annulus, m
  double height = 0;  // above the floor, m; 0 where the annulus holds no sand
};

// Annuli [k w, (k+1) w) about `axis` for k = 0 .. up to one empty bin past the outermost sand.
// Height per annulus = max z + dp/2 of its sand - floor_z (the top face of its highest
// particle; the maximum rather than a mean, so a thin veneer still reads as its real depth),
// or 0 where it holds none. Throws Error for bin_width <= 0.
std::vector<ProfileBin> radialProfile(const SandPoints& sand, const VerticalAxis& axis,
                                      double floor_z, double particle_spacing, double bin_width);

// Height of the deposit at the centre: max z + dp/2 - floor_z over sand whose centre lies
// within `within_radius` of the axis (the column collapse uses R_i / 4, wide enough to hold
// several particles at any resolution, narrow enough to sit on the summit). 0 if none.
double depositHeight(const SandPoints& sand, const VerticalAxis& axis, double floor_z,
                     double particle_spacing, double within_radius);

}  // namespace scree::post
