// SPDX-License-Identifier: Apache-2.0
#include "scree/post/column.h"

#include <algorithm>
#include <string>

#include "scree/core/error.h"

namespace scree::post {

InitialColumn measureInitialColumn(const SandPoints& sand, double dp) {
  if (sand.size() == 0) throw Error("the first frame holds no sand: no initial column to measure");
  if (!(dp > 0))
    throw Error("particle spacing " + std::to_string(dp) +
                " m: must be positive to measure "
                "the initial column");
  InitialColumn c;
  c.axis = massCentreAxis(sand);
  const std::vector<double> r = radialDistances(sand, c.axis);
  const auto [zmin, zmax] = std::minmax_element(sand.z.begin(), sand.z.end());
  c.floor_z = *zmin - 0.5 * dp;
  c.radius = *std::max_element(r.begin(), r.end()) + 0.5 * dp;
  c.height = *zmax + 0.5 * dp - c.floor_z;
  c.aspect_ratio = c.height / c.radius;
  return c;
}

}  // namespace scree::post
