// SPDX-License-Identifier: Apache-2.0
#pragma once
// The stress a fill starts with (fills[].initial_stress). geostatic: the fill as a layer at
// rest under its own weight. At depth d below its top, measured along the top's normal n
// (fills[].surface_normal, default against gravity), the plane normal to n carries the weight
// above it, sigma n = rho0 d g, and the stresses along the layer are K0 times its normal
// stress (K0 = fills[].k0, default nu/(1 - nu): a laterally confined elastic column at rest,
// REFERENCE.md). On a level top that is sigma_v = -rho0 |g| d, sigma_h = K0 sigma_v; on a
// layer parallel to a slope it is the infinite slope's equilibrium. So a fill at rest starts
// in equilibrium instead of falling into it. The pressure P = -tr(sigma)/3 is carried by the
// density rho0 (1 + P/K) (it takes effect with integrated density; summed density recomputes it
// from the positions) and the rest by the deviatoric stress. A state outside the yield surface is
// returned onto it by the solver's first step.
#include <optional>
#include <string>
#include <vector>

#include "scree/core/run_parameters.h"
#include "scree/geometry/scene_builder.h"

namespace scree::geometry {

// Writes density and deviatoric stress of every geostatic fill of the scene; needs the
// resolved stiffness (params.bulk_modulus).
void applyInitialStress(BuiltScene& scene, const RunParameters& params);

// The K0 in which a cohesionless geostatic start whose top is inclined theta to the plane
// normal to g lies inside the Mohr-Coulomb surface of friction angle phi (radians): Rankine's
// active to passive ratio, (1 - sin phi)/(1 + sin phi) to its inverse, on a level top; none
// where tan theta > tan phi.
struct K0Range {
  double lo = 0, hi = 0;
};
std::optional<K0Range> admissibleK0(double phi, double tan_theta);

// The friction angle (radians) that a geostatic start of ratio K0 on a top inclined theta
// mobilises, asin((s1 - s3)/(s1 + s3)) of its principal stresses; depth-independent.
double mobilisedFrictionAngle(double k0, double tan_theta);

// One line per geostatic fill for the pre-flight report: its K0, the top's inclination, the
// friction it mobilises, and a warning where the start lies beyond the yield surface.
std::vector<std::string> describeInitialStress(const BuiltScene& scene,
                                               const RunParameters& params);

}  // namespace scree::geometry
