// SPDX-License-Identifier: Apache-2.0
#include "scree/post/obstacle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scree::post {

Footprint footprint(const std::vector<SlopePoint>& obstacle, double dp) {
  Footprint f;
  if (obstacle.empty()) return f;
  f.found = true;
  f.s_front = f.t_min = std::numeric_limits<double>::infinity();
  f.s_rear = f.t_max = -f.s_front;
  for (const SlopePoint& p : obstacle) {
    f.s_front = std::min(f.s_front, p.s - 0.5 * dp);
    f.s_rear = std::max(f.s_rear, p.s + 0.5 * dp);
    f.t_min = std::min(f.t_min, p.t - 0.5 * dp);
    f.t_max = std::max(f.t_max, p.t + 0.5 * dp);
  }
  return f;
}

// Row by row down the lee (kVacuumDefinition): an open wake, reaching the front, is a vacuum
// as much as the closed triangle behind a cylinder, and holes in the flow away from the wake
// (a coarse or thinning stream) cannot join it to the map's edge.
Vacuum vacuum(const HeightMap& m, const Footprint& fp) {  // every obstacle's cells alike
  Vacuum v;
  if (!fp.found || m.ni == 0 || m.nj == 0) return v;
  const auto empty = [&](std::size_t k) { return m.sand[k] == 0 && m.wall[k] < 0; };
  const long jc = static_cast<long>(std::floor(0.5 * (fp.t_min + fp.t_max) / m.cell)) - m.j0;
  if (jc < 0 || jc >= static_cast<long>(m.nj)) return v;
  const auto j = static_cast<std::size_t>(jc);
  std::size_t rows = 0;
  for (std::size_t i = 0; i < m.ni; ++i) {
    if (!(m.sCentre(i) > fp.s_rear)) continue;
    const std::size_t k = m.at(i, j);
    if (m.wall[k] >= 0) {
      if (rows == 0) continue;  // a structure right behind it (the building behind a wedge)
      break;                    // the next structure ends this wake
    }
    if (m.sand[k] > 0) break;  // the flow has closed behind the obstacle
    std::size_t left = j, right = j;
    while (left > 0 && empty(m.at(i, left - 1))) --left;
    while (right + 1 < m.nj && empty(m.at(i, right + 1))) ++right;
    if (left == 0 || right + 1 == m.nj) {  // no flow on one side: past the front
      v.open = rows > 0;
      break;
    }
    ++rows;
    v.area += static_cast<double>(right - left + 1) * m.cell * m.cell;
    if (i + 1 == m.ni) v.open = true;
  }
  v.length = static_cast<double>(rows) * m.cell;
  v.regions = rows > 0 ? 1 : 0;
  return v;
}

Upstream upstreamFlow(const HeightMap& m, const std::vector<SlopePoint>& sand, const Footprint& fp,
                      double upstream_distance, double shock_factor, double gravity,
                      double slope_angle) {
  Upstream u;
  if (!fp.found || m.ni == 0) return u;
  const double a = upstream_distance > 0 ? upstream_distance : 3 * fp.width();
  u.window_start = fp.s_front - 2 * a;
  u.window_end = fp.s_front - a;
  const auto inStrip = [&](double t) { return t >= fp.t_min && t <= fp.t_max; };
  // Depth of each row: mean height of its strip cells holding sand (-1: none).
  std::vector<double> depth(m.ni, -1);
  double window_sum = 0;
  std::size_t window_cells = 0;
  for (std::size_t i = 0; i < m.ni; ++i) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t j = 0; j < m.nj; ++j) {
      const std::size_t k = m.at(i, j);
      if (!inStrip(m.tCentre(j)) || m.sand[k] == 0) continue;
      sum += m.height[k];
      ++n;
    }
    if (n > 0) depth[i] = sum / static_cast<double>(n);
    const double s = m.sCentre(i);
    if (s >= u.window_start && s < u.window_end) {
      window_sum += sum;
      window_cells += n;
    }
  }
  if (window_cells > 0) u.depth = window_sum / static_cast<double>(window_cells);
  double mass = 0, momentum = 0;
  for (const SlopePoint& p : sand)
    if (p.s >= u.window_start && p.s < u.window_end && inStrip(p.t)) {
      mass += p.mass;
      momentum += p.mass * p.speed;
    }
  if (mass > 0) u.speed = momentum / mass;
  const double gn = gravity * std::cos(slope_angle);
  if (u.depth > 0 && gn > 0) u.froude = u.speed / std::sqrt(gn * u.depth);
  if (!(u.depth > 0)) return u;
  for (std::size_t i = 0; i < m.ni; ++i) {
    const double s = m.sCentre(i);
    if (s < u.window_end || s >= fp.s_front) continue;
    if (depth[i] > shock_factor * u.depth) {
      u.shock = true;
      u.standoff = fp.s_front - static_cast<double>(m.i0 + static_cast<long>(i)) * m.cell;
      break;
    }
  }
  return u;
}

}  // namespace scree::post
