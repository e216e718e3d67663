// SPDX-License-Identifier: Apache-2.0
#pragma once
// Mirror images of particles across a symmetry plane (RunParameters::symmetry_planes), the
// one rule shared by the solver's ghost particles and sphpost's whole scene: positions
// reflected, every other vector (3 components) with its component across the plane negated,
// symmetric tensors (6: xx yy zz xy yz zx) with the two shear components that hold the
// plane's axis once negated, other fields copied. The image of plane k's id is its
// particle's plus 2^(28 + k), so a particle and its images never share an id (ids below
// 2^28: about 268 million particles).
#include <cstdint>
#include <span>
#include <string_view>

#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"

namespace scree {

namespace field {
// Int32, the solver's ghost particles: the id of the real particle a ghost mirrors, -1 for a
// real particle (only in scenes with symmetry planes).
inline constexpr std::string_view kMirrorOf = "mirror_of";
}  // namespace field

// The id offset of images across plane k (the k-th of RunParameters::symmetry_planes).
std::int32_t mirrorIdOffset(std::size_t plane_index);

// Appends the images of particles `sources` across plane `plane_index` of `planes` to the
// set. Where the set has a mirror_of field, an image's is its source's, or its source's id
// where that is real.
void appendMirrorImages(ParticleSet& set, std::span<const std::uint32_t> sources,
                        const std::vector<SymmetryPlane>& planes, std::size_t plane_index);

// True where plane k shares its axis with another plane: the two face each other across a
// slab (sphprep allows no other pair), a plane-strain scene of the slab's width: no image of
// the slab is the whole scene, so sphpost leaves that axis folded.
bool isSlabPlane(const std::vector<SymmetryPlane>& planes, std::size_t plane_index);

// The sign a vector's component c (0-2) or a symmetric tensor's (6 components) takes across
// a plane normal to `axis`.
double mirrorSign(int components, int c, int axis);

}  // namespace scree
