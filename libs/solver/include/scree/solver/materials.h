// SPDX-License-Identifier: Apache-2.0
#pragma once
// Elastic-perfectly-plastic soil (Bui et al. 2008; as used by Abdelrazek et al. 2016).
// Two layers (STYLE.md lesson 5): YieldSurface is the trivially copyable view used in the
// loop; makeYieldSurface() is the host side that reads the named model and its constants.
//
// Every surface here is a cone in the (P, sqrt(J2)) plane, sqrt(J2) <= k + m P with
// P = -tr(sigma)/3 (compression positive) and J2 = S:S/2:
//   mohr_coulomb_j2              m = tan(phi), k = c (the seed's "scale the deviatoric
//                                stress back to S_f = c + P tan(phi)"; a Drucker-Prager-like
//                                cone, not true Mohr-Coulomb: SPEC section 3)
//   drucker_prager_plane_strain  m = 3 alpha, k = k_c with alpha = tan(phi)/sqrt(9+12tan^2),
//                                k_c = 3c/sqrt(9+12tan^2) (Bui 2008 eq. 25-26)
//   drucker_prager_compression   m = 6 sin(phi)/(sqrt(3)(3 - sin(phi))),
//                                k = 6 c cos(phi)/(sqrt(3)(3 - sin(phi))): the cone through
//                                Mohr-Coulomb's triaxial-compression corners
//   elastic                      no yield (m = infinity), no tension cut
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "scree/core/run_parameters.h"

namespace scree::solver {

// Deviatoric stress components in the order xx yy zz xy yz zx.
using Sym6 = std::array<double, 6>;

struct YieldSurface {
  bool plastic = true;
  double slope = 0;     // m in sqrt(J2) <= k + m P; Mohr-Coulomb: sin(phi)
  double cohesion = 0;  // k; Mohr-Coulomb: c cos(phi)
  // The hexagonal Mohr-Coulomb pyramid instead of a cone: (s1' - s3')/2 <= k + m (s1' + s3')/2
  // on the largest and smallest principal compressions s1', s3'. Same apex -k/m.
  bool mohr_coulomb = false;

  // Pressure below which the soil is in tension beyond its strength: the apex of the cone.
  double tensionCutoffPressure() const { return plastic ? -cohesion / slope : -INFINITY; }
};

// The surface of material.model, from the function its table row names (materials.cpp).
YieldSurface makeYieldSurface(const MaterialParameters& m);
#define SCREE_DECLARE_YIELD(name, function, summary) \
  YieldSurface function(const MaterialParameters& m);
SCREE_YIELD_SURFACES(SCREE_DECLARE_YIELD)
#undef SCREE_DECLARE_YIELD

inline double secondInvariant(const Sym6& s) {  // J2 = S:S/2
  return 0.5 * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) + s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
}

inline double thirdInvariant(const Sym6& s) {  // J3 = det(S)
  return s[0] * (s[1] * s[2] - s[4] * s[4]) - s[3] * (s[3] * s[2] - s[4] * s[5]) +
         s[5] * (s[3] * s[4] - s[1] * s[5]);
}

// The largest and smallest principal values of a deviatoric stress, from its invariants
// (s_k = 2 sqrt(J2/3) cos(theta - 2 pi k / 3), cos 3 theta = (3 sqrt 3 / 2) J3 / J2^1.5).
inline void principalExtremes(const Sym6& s, double& largest, double& smallest) {
  const double j2 = secondInvariant(s);
  if (!(j2 > 0)) {
    largest = smallest = 0;
    return;
  }
  const double c3 =
      std::clamp(1.5 * std::sqrt(3.0) * thirdInvariant(s) / (j2 * std::sqrt(j2)), -1.0, 1.0);
  const double theta = std::acos(c3) / 3.0, radius = 2.0 * std::sqrt(j2 / 3.0);
  largest = radius * std::cos(theta);
  smallest = radius * std::cos(theta + 2.0 * std::numbers::pi / 3.0);
}

// Return mapping (Bui 2008 section 3.3, in the order of SPEC section 6):
// (1) tension cracking: where P is below the cone's apex the normal stresses are shifted up
//     to the apex and, since the apex carries no shear, the deviatoric stress is reset;
// (2) scale back: where sqrt(J2) > k + m P, S <- S (k + m P) / sqrt(J2).
// Takes the pressure from the equation of state and returns the effective pressure used in
// the momentum equation; modifies S in place.
inline double returnMap(const YieldSurface& y, double pressure, Sym6& s) {
  if (!y.plastic) return pressure;
  const double apex = y.tensionCutoffPressure();
  if (pressure <= apex) {
    s = {0, 0, 0, 0, 0, 0};
    return apex;
  }
  if (y.mohr_coulomb) {
    // Compressions s' = P - s: (s1' - s3')/2 = (s_max - s_min)/2, (s1' + s3')/2 = P - (s_max +
    // s_min)/2. S scaled by r keeps P and the Lode angle: r (half_range + m half_sum) <= k + m P.
    double s_max = 0, s_min = 0;
    principalExtremes(s, s_max, s_min);
    const double need = 0.5 * (s_max - s_min) + y.slope * 0.5 * (s_max + s_min);
    const double have = y.cohesion + y.slope * pressure;
    if (need > have) {
      const double r = have / need;
      for (double& c : s) c *= r;
    }
    return pressure;
  }
  const double strength = y.cohesion + y.slope * pressure;
  const double j2 = secondInvariant(s);
  if (j2 > strength * strength) {
    const double r = strength / std::sqrt(j2);
    for (double& c : s) c *= r;
  }
  return pressure;
}

// Jaumann rate of the deviatoric stress (SPEC section 2):
// dS/dt = 2 mu (eps_dot - tr(eps_dot)/3 I) + S omega^T + omega S, with grad v given as
// L[a][b] = dv_a/dx_b (row-major 9 numbers). Always inlined: it runs per particle in the
// integrators' loops, where GCC's size heuristics may leave it a call (docs/performance.md).
[[gnu::always_inline]] inline Sym6 jaumannRate(double shear_modulus, const double* L,
                                               const Sym6& s) {
  const double exx = L[0], eyy = L[4], ezz = L[8];
  const double exy = 0.5 * (L[1] + L[3]), eyz = 0.5 * (L[5] + L[7]), ezx = 0.5 * (L[6] + L[2]);
  // omega_ab = (L_ab - L_ba)/2: w_xy, w_yz, w_zx (antisymmetric)
  const double wxy = 0.5 * (L[1] - L[3]), wyz = 0.5 * (L[5] - L[7]), wzx = 0.5 * (L[6] - L[2]);
  const double tr3 = (exx + eyy + ezz) / 3.0;
  const double sxx = s[0], syy = s[1], szz = s[2], sxy = s[3], syz = s[4], szx = s[5];
  // (S omega^T + omega S)_ab = omega_ac S_cb - S_ac omega_cb... written out per component with
  // omega = [[0, wxy, -wzx], [-wxy, 0, wyz], [wzx, -wyz, 0]].
  // R = omega S - S omega (equal to S omega^T + omega S since omega^T = -omega).
  const double o[3][3] = {{0, wxy, -wzx}, {-wxy, 0, wyz}, {wzx, -wyz, 0}};
  const double S[3][3] = {{sxx, sxy, szx}, {sxy, syy, syz}, {szx, syz, szz}};
  auto rot = [&](int a, int b) {
    double r = 0;
    for (int c = 0; c < 3; ++c) r += o[a][c] * S[c][b] - S[a][c] * o[c][b];
    return r;
  };
  const double g = 2.0 * shear_modulus;
  return {g * (exx - tr3) + rot(0, 0), g * (eyy - tr3) + rot(1, 1), g * (ezz - tr3) + rot(2, 2),
          g * exy + rot(0, 1),         g * eyz + rot(1, 2),         g * ezx + rot(2, 0)};
}

}  // namespace scree::solver
