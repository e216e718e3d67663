// SPDX-License-Identifier: Apache-2.0
// The slope surface of post.surface: a polyline in the (s, h) plane of the slope frame. The
// stake rows' panels (45 deg then 20 deg, joined along a line across the flow) are such a
// surface; heights measured from one plane read the sand on the steep panel as deep.
#include <cmath>
#include <limits>

#include "scree/post/slope_setup.h"

namespace scree::post {

double heightAboveSurface(const std::vector<std::array<double, 2>>& v, double s, double h) {
  if (v.size() < 2) return h;
  const double inf = std::numeric_limits<double>::infinity();
  const std::size_t last = v.size() - 2;  // index of the last segment
  // The unit normal on the flow's side of segment k: its direction turned left.
  const auto normal = [&](std::size_t k) {
    const double ds = v[k + 1][0] - v[k][0], dh = v[k + 1][1] - v[k][1];
    const double len = std::hypot(ds, dh);
    return std::array<double, 2>{-dh / len, ds / len};
  };
  double best = inf, sign = 1;
  for (std::size_t k = 0; k <= last; ++k) {
    const std::array<double, 2>& a = v[k];
    const double ds = v[k + 1][0] - a[0], dh = v[k + 1][1] - a[1];
    const double u = ((s - a[0]) * ds + (h - a[1]) * dh) / (ds * ds + dh * dh);
    // The first and last pieces go on without end (sand past the profile's ends).
    const double lo = k == 0 ? -inf : 0.0, hi = k == last ? inf : 1.0;
    const double uc = std::fmax(lo, std::fmin(hi, u));
    const double qs = a[0] + uc * ds, qh = a[1] + uc * dh;
    const double d = std::hypot(s - qs, h - qh);
    if (!(d < best)) continue;
    best = d;
    std::array<double, 2> n = normal(k);
    if (uc != u) {
      // Nearest at a vertex: its side is told by the mean of the two pieces' normals.
      const std::size_t other = uc <= 0 ? k - 1 : k + 1;
      const std::array<double, 2> m = normal(other);
      n = {n[0] + m[0], n[1] + m[1]};
    }
    sign = (s - qs) * n[0] + (h - qh) * n[1] < 0 ? -1.0 : 1.0;
  }
  return sign * best;
}

double surfaceLevel(const std::vector<std::array<double, 2>>& v, double s) {
  if (v.size() < 2) return 0;
  std::size_t k = 0;  // the segment holding s, or the end piece extended
  while (k + 2 < v.size() && s > v[k + 1][0]) ++k;
  const double ds = v[k + 1][0] - v[k][0];
  if (!(ds > 0)) return v[k][1];  // a vertical step: its upper end
  return v[k][1] + (s - v[k][0]) / ds * (v[k + 1][1] - v[k][1]);
}

}  // namespace scree::post
