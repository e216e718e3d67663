// SPDX-License-Identifier: Apache-2.0
#pragma once
// The SPH equations for one pair (SPEC section 3), written once and called by the driver.
// Notation: x_ij = x_i - x_j, v_ij = v_i - v_j, g = grad_i W_ij = F(r) x_ij.

namespace scree::solver {

// Monaghan (1992) artificial viscosity Pi_ij: non-zero only for approaching pairs
// (v_ij . x_ij < 0), where it is positive, so the pair force it adds always opposes the
// approach and removes kinetic energy (tests/solver/viscosity_test.cpp).
struct ArtificialViscosity {
  double alpha, beta, epsilon, h, sound_speed;
  double operator()(double vdotx, double r2, double rho_i, double rho_j) const {
    if (vdotx >= 0.0) return 0.0;
    // phi = h v.x / D, D = r^2 + eps h^2; (-alpha c phi + beta phi^2) / rho_mean, written over
    // one division (the pair loop's divisions are a good part of its cost).
    const double D = r2 + epsilon * h * h, hv = h * vdotx;
    return hv * (beta * hv - alpha * sound_speed * D) / (D * D * (0.5 * (rho_i + rho_j)));
  }
};

// The pair's stress term (A - Pi I) . g, A = sigma_i/rho_i^2 + sigma_j/rho_j^2
// (xx yy zz xy yz zx): particle i gains m_j times it, j loses m_i times it.
struct PairForce {
  double x, y, z;
  PairForce(const double* A, double pi, double gx, double gy, double gz)
      : x((A[0] - pi) * gx + A[3] * gy + A[5] * gz),
        y(A[3] * gx + (A[1] - pi) * gy + A[4] * gz),
        z(A[5] * gx + A[4] * gy + (A[2] - pi) * gz) {}
};

// The pair's velocity-gradient term -V (v_ij (x) g), row-major, added to L: particle i takes
// it with V = V_j, and j with V = V_i (the sign flips of v_ji and g_ji cancel).
// Inlined always: GCC kept it a call per pair (perf), which also kept the sums in memory.
template <class L9>
[[gnu::always_inline]] inline void addVelocityGradient(L9&& L, double volume, double vx, double vy,
                                                       double vz, double gx, double gy, double gz) {
  const double wx = -volume * vx, wy = -volume * vy, wz = -volume * vz;
  L(0) += wx * gx;
  L(1) += wx * gy;
  L(2) += wx * gz;
  L(3) += wy * gx;
  L(4) += wy * gy;
  L(5) += wy * gz;
  L(6) += wz * gx;
  L(7) += wz * gy;
  L(8) += wz * gz;
}

// The pair's continuity term v_ij . g: both particles add the other's mass times it.
inline double continuityTerm(double vx, double vy, double vz, double gx, double gy, double gz) {
  return vx * gx + vy * gy + vz * gz;
}

// Accumulators of one particle i over its neighbours j. The pair loop adds every pair's terms
// through these functions (and the other particle's share through the same formulas above).
struct PairSums {
  double drho = 0;                // continuity: sum m_j v_ij . g
  double ax = 0, ay = 0, az = 0;  // momentum: sum m_j (A_i + A_j - Pi I) . g, A = sigma/rho^2
  double L[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};  // grad v: sum V_j (v_j - v_i) (x) g

  void continuity(double m_j, double v_dot_g) { drho += m_j * v_dot_g; }
  void continuity(double m_j, double vx, double vy, double vz, double gx, double gy, double gz) {
    continuity(m_j, continuityTerm(vx, vy, vz, gx, gy, gz));
  }
  void momentum(double m_j, const PairForce& f) {
    ax += m_j * f.x;
    ay += m_j * f.y;
    az += m_j * f.z;
  }
  // A is sigma_i/rho_i^2 + sigma_j/rho_j^2 (xx yy zz xy yz zx), pi the viscosity term.
  void momentum(double m_j, const double* A, double pi, double gx, double gy, double gz) {
    momentum(m_j, PairForce(A, pi, gx, gy, gz));
  }
  // (v_ij given; v_j - v_i = -v_ij.) Sign checked by the rigid-rotation test.
  [[gnu::always_inline]] void velocityGradient(double volume_j, double vx, double vy, double vz,
                                               double gx, double gy, double gz) {
    addVelocityGradient([this](int c) -> double& { return L[c]; }, volume_j, vx, vy, vz, gx, gy,
                        gz);
  }
};

// The kernel gradient correction (Bonet & Lok 1999; RunParameters::gradient_correction):
// L <- L M^-1 with M = sum_j V_j (x_j - x_i) (x) grad_i W_ij (symmetric, xx yy zz xy yz zx),
// which is the identity where the support is full and makes a linear field's gradient exact
// where it is cut. Where M is far from invertible (det M below kMinGradientMomentDet: a grain
// with few neighbours in flight, or a thin sheet) L is left as it is, as a corrected
// gradient there would amplify the scatter of a handful of pairs. Returns whether it
// corrected.
inline constexpr double kMinGradientMomentDet = 0.05;  // a flat free surface: about 0.5
template <class L9, class M6>
bool correctGradient(L9&& L, const M6& M) {
  const double a = M(0), b = M(1), c = M(2), xy = M(3), yz = M(4), zx = M(5);
  // Cofactors of the symmetric [[a xy zx] [xy b yz] [zx yz c]].
  const double cxx = b * c - yz * yz, cyy = a * c - zx * zx, czz = a * b - xy * xy;
  const double cxy = zx * yz - xy * c, cyz = xy * zx - a * yz, czx = xy * yz - b * zx;
  const double det = a * cxx + xy * cxy + zx * czx;
  if (!(det > kMinGradientMomentDet)) return false;
  const double inv = 1.0 / det;
  const double Minv[9] = {cxx * inv, cxy * inv, czx * inv, cxy * inv, cyy * inv,
                          cyz * inv, czx * inv, cyz * inv, czz * inv};
  for (int row = 0; row < 3; ++row) {
    const double l0 = L(3 * row), l1 = L(3 * row + 1), l2 = L(3 * row + 2);
    for (int col = 0; col < 3; ++col)
      L(3 * row + col) = l0 * Minv[col] + l1 * Minv[3 + col] + l2 * Minv[6 + col];
  }
  return true;
}

}  // namespace scree::solver
