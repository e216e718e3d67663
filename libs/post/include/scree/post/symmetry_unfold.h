// SPDX-License-Identifier: Apache-2.0
#pragma once
// A run of one side of its symmetry planes (the case's symmetry:, geometry/symmetry.h) made
// whole again for measuring: the solver's ghost particles (mirror_of >= 0) are left out, then
// every particle gets its mirror image across each plane in turn (core/mirror_images.h: a
// quarter column becomes the column), and each wall's load F becomes F + R F, R the
// reflection (the component across the plane cancels, the others double). So every metric of
// sphpost reads the whole scene and needs no factor of its own. Two planes facing each other
// across a slab (plane strain) stay folded: the slab, of its own width, is the scene.
#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"
#include "scree/io/loads.h"

namespace scree::post {

// Unchanged when params has no symmetry plane.
void unfoldSymmetry(const RunParameters& params, ParticleSet& particles);
void unfoldSymmetry(const RunParameters& params, io::LoadSeries& loads);

}  // namespace scree::post
