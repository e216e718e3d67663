// SPDX-License-Identifier: Apache-2.0
#pragma once
// The initial column of an axisymmetric collapse (Lube et al. 2004, J. Fluid Mech. 508): its
// axis, radius R_i, height H_i and aspect ratio a = H_i / R_i, measured from the first frame
// so the metrics never depend on what the case file claims the geometry was.
#include "scree/post/sand.h"

namespace scree::post {

struct InitialColumn {
  VerticalAxis axis;        // through the sand's centre of mass in x, y
  double floor_z = 0;       // min sand z - dp/2: the bottom face of the lowest layer, m
  double radius = 0;        // R_i = max radial distance of a sand centre + dp/2, m
  double height = 0;        // H_i = (max z + dp/2) - floor_z, m
  double aspect_ratio = 0;  // a = H_i / R_i
};

// Each particle stands for a cell of width dp about its centre, hence the dp/2 on the outer
// faces. Throws Error when there is no sand or dp <= 0.
InitialColumn measureInitialColumn(const SandPoints& sand, double particle_spacing);

}  // namespace scree::post
