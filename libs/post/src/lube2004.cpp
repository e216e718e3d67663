// SPDX-License-Identifier: Apache-2.0
// Lube, Huppert, Sparks & Hallworth 2004, J. Fluid Mech. 508 (see /work/shared/REFERENCE.md).
#include "scree/post/lube2004.h"

#include <cmath>

namespace scree::post::lube2004 {

double runoutRatio(double a) { return a < kRunoutBranchAspect ? 1.24 * a : 1.6 * std::sqrt(a); }

double runout(double initial_radius, double a) { return initial_radius * (1 + runoutRatio(a)); }

std::string_view runoutLaw(double a) {
  return a < kRunoutBranchAspect ? "(R_inf - R_i)/R_i = 1.24 a (a < 1.7)"
                                 : "(R_inf - R_i)/R_i = 1.6 a^(1/2) (a >= 1.7)";
}

HeightReference depositHeight(double initial_radius, double initial_height) {
  const double a = initial_height / initial_radius;
  if (a < kHeightBranchAspect) return {initial_height, false, "H_inf = H_i (a < 0.74)"};
  return {0.88 * std::pow(a, 1.0 / 6.0) * initial_radius, true,
          "H_inf/R_i = 0.88 a^(1/6) (a >= 0.74; quoted from secondary sources, wider tolerance)"};
}

double stopTime(double initial_height, double gravity) {
  if (!(gravity > 0)) return std::nan("");  // no gravity, no collapse time scale
  return 3 * std::sqrt(initial_height / gravity);
}

}  // namespace scree::post::lube2004
