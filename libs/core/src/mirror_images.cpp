// SPDX-License-Identifier: Apache-2.0
#include "scree/core/mirror_images.h"

#include <vector>

namespace scree {

std::int32_t mirrorIdOffset(std::size_t plane_index) {
  return static_cast<std::int32_t>(1) << (28 + static_cast<int>(plane_index));
}

bool isSlabPlane(const std::vector<SymmetryPlane>& planes, std::size_t plane_index) {
  for (std::size_t k = 0; k < planes.size(); ++k)
    if (k != plane_index && planes[k].axis == planes[plane_index].axis) return true;
  return false;
}

double mirrorSign(int components, int c, int axis) {
  if (components == 3) return c == axis ? -1.0 : 1.0;
  if (components == 6) {
    // xy (3) holds x and y, yz (4) y and z, zx (5) z and x.
    constexpr int kShearHolding[3][2] = {{3, 5}, {3, 4}, {4, 5}};
    return c == kShearHolding[axis][0] || c == kShearHolding[axis][1] ? -1.0 : 1.0;
  }
  return 1.0;
}

void appendMirrorImages(ParticleSet& set, std::span<const std::uint32_t> sources,
                        const std::vector<SymmetryPlane>& planes, std::size_t plane_index) {
  const SymmetryPlane& plane = planes[plane_index];
  const std::size_t n = set.size(), m = sources.size();
  if (m == 0) return;
  const std::vector<std::uint32_t> from(sources.begin(), sources.end());  // sources may alias
  set.resize(n + m);
  for (const auto& spec : set.fields()) {
    for (int c = 0; c < spec.components; ++c) {
      if (spec.type == FieldType::Int32) {
        auto v = set.i32(spec.name, c);
        for (std::size_t k = 0; k < m; ++k) v[n + k] = v[from[k]];
        continue;
      }
      auto v = set.f64(spec.name, c);
      if (spec.name == field::kPosition && c == plane.axis) {
        for (std::size_t k = 0; k < m; ++k) v[n + k] = 2.0 * plane.position - v[from[k]];
        continue;
      }
      const double sign = mirrorSign(spec.components, c, plane.axis);
      for (std::size_t k = 0; k < m; ++k) v[n + k] = sign * v[from[k]];
    }
  }
  const auto id = set.i32(field::kId);
  const bool tracked = set.hasField(field::kMirrorOf);
  const auto mirror_of = tracked ? set.i32(field::kMirrorOf) : std::span<std::int32_t>{};
  const std::int32_t offset = mirrorIdOffset(plane_index);
  for (std::size_t k = 0; k < m; ++k) {
    if (tracked && mirror_of[n + k] < 0) mirror_of[n + k] = id[from[k]];
    id[n + k] = id[from[k]] + offset;
  }
}

}  // namespace scree
