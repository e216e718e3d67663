// SPDX-License-Identifier: Apache-2.0
#include "scree/post/profile.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "scree/core/error.h"

namespace scree::post {

std::vector<ProfileBin> radialProfile(const SandPoints& sand, const VerticalAxis& axis,
                                      double floor_z, double dp, double bin_width) {
  if (!(bin_width > 0))
    throw Error("profile bin width " + std::to_string(bin_width) + " m: must be positive");
  const std::vector<double> r = radialDistances(sand, axis);
  const double rmax = r.empty() ? 0.0 : *std::max_element(r.begin(), r.end());
  // One empty annulus past the outermost sand, so a plotted profile comes back to the floor.
  const auto bins = static_cast<std::size_t>(std::floor(rmax / bin_width)) + 2;
  std::vector<ProfileBin> out(bins);
  for (std::size_t k = 0; k < bins; ++k) out[k].radius = (static_cast<double>(k) + 0.5) * bin_width;
  for (std::size_t i = 0; i < sand.size(); ++i) {
    const auto k = static_cast<std::size_t>(std::floor(r[i] / bin_width));
    out[k].height = std::max(out[k].height, sand.z[i] + 0.5 * dp - floor_z);
  }
  return out;
}

double depositHeight(const SandPoints& sand, const VerticalAxis& axis, double floor_z, double dp,
                     double within_radius) {
  const std::vector<double> r = radialDistances(sand, axis);
  double h = 0;
  for (std::size_t i = 0; i < sand.size(); ++i)
    if (r[i] <= within_radius) h = std::max(h, sand.z[i] + 0.5 * dp - floor_z);
  return h;
}

}  // namespace scree::post
