// SPDX-License-Identifier: Apache-2.0
#pragma once
// Scaling laws of the axisymmetric granular column collapse measured by Lube, Huppert, Sparks
// & Hallworth (2004), "Axisymmetric collapses of granular columns", J. Fluid Mech. 508,
// 175-199. a = H_i / R_i; the deposit is independent of the friction coefficient.
#include <string_view>

namespace scree::post::lube2004 {

inline constexpr std::string_view kCitation =
    "Lube, Huppert, Sparks & Hallworth 2004, J. Fluid Mech. 508";

// Runout: (R_inf - R_i)/R_i = 1.24 a below a = 1.7, 1.6 a^(1/2) from there on.
inline constexpr double kRunoutBranchAspect = 1.7;
double runoutRatio(double aspect_ratio);
double runout(double initial_radius, double aspect_ratio);  // R_inf, m
std::string_view runoutLaw(double aspect_ratio);

// Final height at the centre: H_inf = H_i below a = 0.74 (the column's top is left
// undisturbed, a truncated cone), H_inf / R_i = 0.88 a^(1/6) above. The upper branch is quoted
// from secondary sources, so a comparison against it deserves a wider tolerance.
inline constexpr double kHeightBranchAspect = 0.74;
struct HeightReference {
  double height = 0;              // H_inf, m
  bool secondary_source = false;  // the 0.88 a^(1/6) branch
  std::string_view law;
};
HeightReference depositHeight(double initial_radius, double initial_height);

// Motion stops after about 3 (H_i / g)^(1/2); g > 0 is the magnitude of gravity, m/s^2.
double stopTime(double initial_height, double gravity);

}  // namespace scree::post::lube2004
