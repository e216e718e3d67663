// SPDX-License-Identifier: Apache-2.0
#include "scree/geometry/initial_stress.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <unordered_map>

namespace scree::geometry {
namespace {

// Two unit vectors normal to `up` and to each other.
void planeAxes(const std::array<double, 3>& up, std::array<double, 3>& a,
               std::array<double, 3>& b) {
  const std::array<double, 3> seed =
      std::abs(up[0]) < 0.9 ? std::array<double, 3>{1, 0, 0} : std::array<double, 3>{0, 1, 0};
  a = {up[1] * seed[2] - up[2] * seed[1], up[2] * seed[0] - up[0] * seed[2],
       up[0] * seed[1] - up[1] * seed[0]};
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  for (double& c : a) c /= n;
  b = {up[1] * a[2] - up[2] * a[1], up[2] * a[0] - up[0] * a[2], up[0] * a[1] - up[1] * a[0]};
}

}  // namespace

void applyInitialStress(BuiltScene& scene, const RunParameters& params) {
  const auto& g = params.gravity;
  const double gm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (!(gm > 0)) return;  // no weight, no geostatic stress
  ParticleSet& set = scene.particles;
  const auto x = set.f64(field::kPosition, 0), y = set.f64(field::kPosition, 1),
             z = set.f64(field::kPosition, 2);
  auto rho = set.f64(field::kDensity);
  const auto kind = set.i32(field::kKind);
  const auto nxw = set.f64(field::kNormal, 0), nyw = set.f64(field::kNormal, 1),
             nzw = set.f64(field::kNormal, 2);
  double* s[6];
  for (int c = 0; c < 6; ++c) s[c] = set.f64(field::kDeviatoricStress, c).data();
  const double rho0 = params.material.density, K = params.bulk_modulus;
  const double nu = params.material.poisson_ratio;
  const double cell = params.particle_spacing;
  for (const FillRange& fill : scene.fill_ranges) {
    if (fill.initial_stress != InitialStress::geostatic) continue;
    const double k0 = fill.k0 >= 0 ? fill.k0 : nu / (1 - nu);
    const std::array<double, 3> n =
        fill.surface_normal.value_or(std::array<double, 3>{-g[0] / gm, -g[1] / gm, -g[2] / gm});
    std::array<double, 3> a{}, b{};
    planeAxes(n, a, b);
    // Gravity across the top (g . n < 0) and along it (g_t: zero for a top normal to g).
    const bool level = !fill.surface_normal;
    const double gn = level ? -gm : g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
    const std::array<double, 3> gt =
        level ? std::array<double, 3>{0, 0, 0}
              : std::array<double, 3>{g[0] - gn * n[0], g[1] - gn * n[1], g[2] - gn * n[2]};
    // The fill's top in each column (a cell of the plane normal to n): depth is measured from
    // the top particle's upper face, half a layer above its centre.
    auto planeAt = [&](const std::array<double, 3>& q) {
      return std::array<double, 2>{q[0] * a[0] + q[1] * a[1] + q[2] * a[2],
                                   q[0] * b[0] + q[1] * b[1] + q[2] * b[2]};
    };
    auto cellKey = [](std::int64_t iu, std::int64_t iv) {
      return (static_cast<std::uint64_t>(iu + (1LL << 31)) << 32) ^
             static_cast<std::uint64_t>(iv + (1LL << 31));
    };
    auto cellOf = [&](double w) { return static_cast<std::int64_t>(std::floor(w / cell)); };
    auto heightAt = [&](const std::array<double, 3>& q) {
      return q[0] * n[0] + q[1] * n[1] + q[2] * n[2];
    };
    auto at = [&](std::size_t i) { return std::array<double, 3>{x[i], y[i], z[i]}; };
    auto key = [&](std::size_t i) {
      const auto w = planeAt(at(i));
      return cellKey(cellOf(w[0]), cellOf(w[1]));
    };
    auto height = [&](std::size_t i) { return heightAt(at(i)); };
    struct Column {
      double bottom, top, u, v;  // heights along n; the first particle's place in the plane
    };
    std::unordered_map<std::uint64_t, Column> column;
    for (std::size_t i = fill.first; i < fill.first + fill.count; ++i) {
      const auto w = planeAt(at(i));
      auto [it, fresh] = column.try_emplace(key(i), Column{height(i), height(i), w[0], w[1]});
      if (!fresh)
        it->second.bottom = std::min(it->second.bottom, height(i)),
        it->second.top = std::max(it->second.top, height(i));
    }
    // sigma at depth d (xx yy zz xy yz zx).
    const int row[6] = {0, 1, 2, 0, 1, 2}, col[6] = {0, 1, 2, 1, 2, 0};
    auto stressAt = [&](double depth, double out[6]) {
      // The infinite layer at rest (e.g. Craig's Soil Mechanics, infinite slopes): the plane
      // normal to n at depth d carries the weight above it, sigma n = rho0 d g; stresses
      // along the layer are K0 sigma_nn. sigma = sigma_nn (K0 I + (1 - K0) n n) + t n + n t,
      // with t = rho0 d g_t; for a top normal to g, sigma_nn = -rho0 |g| d (the level case).
      const double snn = rho0 * depth * gn;
      for (int c = 0; c < 6; ++c) {
        const int r = row[c], q = col[c];
        out[c] = snn * ((c < 3 ? k0 : 0.0) + (1 - k0) * n[r] * n[q]);
        if (!level) out[c] += rho0 * depth * (gt[r] * n[q] + n[r] * gt[q]);
      }
      return snn;
    };
    for (std::size_t i = fill.first; i < fill.first + fill.count; ++i) {
      const double depth = column[key(i)].top - height(i) + 0.5 * fill.layer_spacing;
      double sigma[6];
      const double snn = stressAt(depth, sigma);
      const double P = -snn * (1 + 2 * k0) / 3;  // -tr(sigma)/3: the shear part has no trace
      for (int c = 0; c < 6; ++c) s[c][i] = sigma[c] + (c < 3 ? P : 0.0);
      rho[i] = rho0 * (1 + P / K);
    }
    // The walls under the fill carry its weight from the start: a wall particle holds only a
    // pressure, set to the normal stress the layer's field puts on the wall's face there,
    // -n_w . sigma . n_w (n_w its stored normal). Left at rho0 they would start unloaded and
    // the fill would fall onto them and ring (the dynamic boundary's pressure comes from its
    // density; DualSPHysics starts its boundary particles hydrostatic for the same reason).
    // Walls beside the fill (a hopper's) start at rho0: not yet loaded.
    const double reach = params.kernelSupportRadius() + 3 * cell;
    for (std::size_t i = 0; i < set.size(); ++i) {
      if (kind[i] != kWall) continue;
      // A wall kept behind a symmetry plane lies under the mirror image of the sand: it is
      // looked up where its own image across the plane is, on the simulated side.
      std::array<double, 3> q = at(i);
      for (const SymmetryPlane& plane : params.symmetry_planes)
        if ((q[plane.axis] - plane.position) * plane.side < 0 && std::abs(n[plane.axis]) < 1e-9)
          q[plane.axis] = 2 * plane.position - q[plane.axis];
      // The nearest columns in the plane (the 3 x 3 cells around; ties averaged, so that a
      // wall particle midway between columns, as on a symmetry plane, sees both alike).
      const auto w = planeAt(q);
      const std::int64_t cu = cellOf(w[0]), cv = cellOf(w[1]);
      double nearest = std::numeric_limits<double>::infinity(), bottom = 0, top = 0;
      int ties = 0;
      for (std::int64_t du = -1; du <= 1; ++du)
        for (std::int64_t dv = -1; dv <= 1; ++dv) {
          const auto it = column.find(cellKey(cu + du, cv + dv));
          if (it == column.end()) continue;
          const Column& c = it->second;
          const double d2 = (c.u - w[0]) * (c.u - w[0]) + (c.v - w[1]) * (c.v - w[1]);
          if (d2 < nearest - 1e-12 * cell * cell) nearest = d2, bottom = top = 0, ties = 0;
          if (d2 <= nearest + 1e-12 * cell * cell) bottom += c.bottom, top += c.top, ++ties;
        }
      // Under a column a wall particle is 0 or 0.71 cells from it (lattices in step or offset
      // by half a spacing); one a cell or more away is beside the fill.
      if (ties == 0 || nearest > 0.75 * cell * cell) continue;
      bottom /= ties, top /= ties;
      const double below = bottom - heightAt(q);
      if (!(below > 0) || below > reach) continue;
      double sigma[6];
      stressAt(top - heightAt(q) + 0.5 * fill.layer_spacing, sigma);
      const double m[3] = {nxw[i], nyw[i], nzw[i]};
      const double sn =
          m[0] * m[0] * sigma[0] + m[1] * m[1] * sigma[1] + m[2] * m[2] * sigma[2] +
          2 * (m[0] * m[1] * sigma[3] + m[1] * m[2] * sigma[4] + m[2] * m[0] * sigma[5]);
      rho[i] = rho0 * (1 + std::max(-sn, 0.0) / K);
    }
  }
}

std::optional<K0Range> admissibleK0(double phi, double tan_theta) {
  // The Mohr circle of sigma_nn = -1, shear tan theta and K0 along the layer has centre
  // (1 + K0)/2 and radius sqrt(((1 - K0)/2)^2 + tan^2 theta); the third principal stress,
  // K0, lies on it. Inside the cone while radius <= sin(phi) centre: a quadratic in K0,
  // (1 - S) K0^2 - 2 (1 + S) K0 + 1 - S + 4 tan^2 theta <= 0 with S = sin^2 phi, whose roots
  // are Rankine's active and passive ratios on a level top.
  const double S = std::sin(phi) * std::sin(phi), t2 = tan_theta * tan_theta;
  const double disc = 4 * S - 4 * t2 * (1 - S);  // >= 0 while tan theta <= tan phi
  if (!(disc >= 0) || !(S < 1)) return std::nullopt;
  return K0Range{((1 + S) - std::sqrt(disc)) / (1 - S), ((1 + S) + std::sqrt(disc)) / (1 - S)};
}

double mobilisedFrictionAngle(double k0, double tan_theta) {
  const double centre = 0.5 * (1 + k0);
  const double radius = std::sqrt(0.25 * (1 - k0) * (1 - k0) + tan_theta * tan_theta);
  return std::asin(std::min(1.0, radius / centre));
}

std::vector<std::string> describeInitialStress(const BuiltScene& scene,
                                               const RunParameters& params) {
  std::vector<std::string> lines;
  const auto& g = params.gravity;
  const double gm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (!(gm > 0)) return lines;
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  const double phi = params.material.friction_angle, nu = params.material.poisson_ratio;
  for (const FillRange& fill : scene.fill_ranges) {
    if (fill.initial_stress != InitialStress::geostatic) continue;
    const double k0 = fill.k0 >= 0 ? fill.k0 : nu / (1 - nu);
    double tan_theta = 0;
    if (fill.surface_normal) {
      const auto& n = *fill.surface_normal;
      const double gn = -(g[0] * n[0] + g[1] * n[1] + g[2] * n[2]) / gm;  // cos theta
      tan_theta = std::sqrt(std::max(0.0, 1 - gn * gn)) / gn;
    }
    char text[400];
    const double mobilised = mobilisedFrictionAngle(k0, tan_theta);
    const auto range = admissibleK0(phi, tan_theta);
    std::snprintf(text, sizeof text,
                  "%s: geostatic start, top inclined %.3g deg to the plane normal to g, K0 %.3g "
                  "(%s): it mobilises %.3g deg of phi %.3g deg",
                  fill.name.c_str(), std::atan(tan_theta) * kDeg, k0,
                  fill.k0 >= 0 ? "k0" : "nu/(1 - nu)", mobilised * kDeg, phi * kDeg);
    std::string line = text;
    if (!range) {
      line += "; warning: the top is steeper than phi, no K0 holds it (it will slide)";
    } else if (k0 < range->lo || k0 > range->hi) {
      std::snprintf(text, sizeof text,
                    "; warning: beyond the Mohr-Coulomb surface, so it yields at once and "
                    "falls out of equilibrium; a k0 from %.3g to %.3g starts inside it",
                    range->lo, range->hi);
      line += text;
    }
    lines.push_back(line);
  }
  return lines;
}

}  // namespace scree::geometry
