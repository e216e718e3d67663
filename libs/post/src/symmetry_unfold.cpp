// SPDX-License-Identifier: Apache-2.0
#include "scree/post/symmetry_unfold.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "scree/core/mirror_images.h"

namespace scree::post {

void unfoldSymmetry(const RunParameters& params, ParticleSet& particles) {
  if (params.symmetry_planes.empty()) return;
  if (particles.hasField(field::kMirrorOf)) {
    const auto mirror_of = particles.i32(field::kMirrorOf);
    std::vector<std::uint32_t> real;
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (mirror_of[i] < 0) real.push_back(static_cast<std::uint32_t>(i));
    particles.keep(real);
  }
  // A slab's two planes stay folded: the slab is the plane-strain scene (isSlabPlane).
  for (std::size_t k = 0; k < params.symmetry_planes.size(); ++k) {
    if (isSlabPlane(params.symmetry_planes, k)) continue;
    std::vector<std::uint32_t> all(particles.size());
    std::iota(all.begin(), all.end(), 0u);
    appendMirrorImages(particles, all, params.symmetry_planes, k);
  }
  // Every particle is now one of the whole scene's, none a solver's image (post::sandPoints
  // leaves images out).
  if (particles.hasField(field::kMirrorOf)) {
    const auto mirror_of = particles.i32(field::kMirrorOf);
    std::fill(mirror_of.begin(), mirror_of.end(), -1);
  }
}

void unfoldSymmetry(const RunParameters& params, io::LoadSeries& loads) {
  const auto& planes = params.symmetry_planes;
  for (auto& row : loads.force)
    for (auto& f : row)
      for (std::size_t k = 0; k < planes.size(); ++k) {
        if (isSlabPlane(planes, k)) continue;  // the slab's loads are its own width's
        const SymmetryPlane& plane = planes[k];
        for (int c = 0; c < 3; ++c)
          f[static_cast<std::size_t>(c)] =
              c == plane.axis ? 0.0 : 2.0 * f[static_cast<std::size_t>(c)];
      }
}

}  // namespace scree::post
