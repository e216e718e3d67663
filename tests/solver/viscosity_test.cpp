// SPDX-License-Identifier: Apache-2.0
// The pair physics of pair_physics.h: Monaghan's artificial viscosity must only ever remove
// kinetic energy and must conserve momentum (SPEC section 3); the velocity-gradient sum must
// have the sign that reproduces a linear velocity field.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#include "scree/solver/kernels.h"
#include "scree/solver/pair_physics.h"

namespace scree::solver {
namespace {

// Same portable generator as cell_grid_test.cpp: uniform in [0, 1) from two mt19937 draws.
double uniform(std::mt19937& g) {
  const auto a = static_cast<std::uint32_t>(g() >> 5), b = static_cast<std::uint32_t>(g() >> 6);
  return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
}
double between(std::mt19937& g, double lo, double hi) { return lo + (hi - lo) * uniform(g); }

struct PairResult {
  std::array<double, 3> ai, aj;  // accelerations from viscosity alone
  double vdotx;
};

// Evaluates the pair from both sides exactly as the solver's loop does: x_ij = x_i - x_j,
// g = F(r) x_ij, Pi from v_ij . x_ij, and the momentum sum with zero stress (A = 0).
PairResult viscousPair(const ArtificialViscosity& visc, const CubicSpline& k, double m,
                       const std::array<double, 3>& xi, const std::array<double, 3>& xj,
                       const std::array<double, 3>& vi, const std::array<double, 3>& vj,
                       double rhoi, double rhoj) {
  auto side = [&](const std::array<double, 3>& xa, const std::array<double, 3>& xb,
                  const std::array<double, 3>& va, const std::array<double, 3>& vb, double ra,
                  double rb, double* vdx) {
    const double dx = xa[0] - xb[0], dy = xa[1] - xb[1], dz = xa[2] - xb[2];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double F = k.gradFactor(std::sqrt(r2));
    const double vdotx = (va[0] - vb[0]) * dx + (va[1] - vb[1]) * dy + (va[2] - vb[2]) * dz;
    *vdx = vdotx;
    const double pi = visc(vdotx, r2, ra, rb);
    const double A[6] = {0, 0, 0, 0, 0, 0};
    PairSums s;
    s.momentum(m, A, pi, F * dx, F * dy, F * dz);
    return std::array<double, 3>{s.ax, s.ay, s.az};
  };
  PairResult r;
  double other;
  r.ai = side(xi, xj, vi, vj, rhoi, rhoj, &r.vdotx);
  r.aj = side(xj, xi, vj, vi, rhoj, rhoi, &other);
  EXPECT_EQ(other, r.vdotx);  // v_ji . x_ji = v_ij . x_ij
  return r;
}

TEST(ArtificialViscosity, NeverCreatesEnergyAndConservesMomentum) {
  std::mt19937 g(12345);
  int approaching = 0, receding = 0;
  for (int n = 0; n < 10000; ++n) {
    const double h = between(g, 0.001, 0.1);
    const ArtificialViscosity visc{between(g, 0.01, 1.0), n % 3 == 0 ? 0.0 : between(g, 0.0, 1.0),
                                   0.01, h, between(g, 1.0, 500.0)};
    const CubicSpline k(h);
    const double m = between(g, 1e-6, 1.0);
    std::array<double, 3> xi{}, xj{}, vi{}, vj{};
    double r2 = 0;
    do {  // a pair inside the support, not coincident
      for (int a = 0; a < 3; ++a) {
        xi[a] = between(g, -1.0, 1.0);
        xj[a] = xi[a] + between(g, -2.0 * h, 2.0 * h);
      }
      r2 = 0;
      for (int a = 0; a < 3; ++a) r2 += (xi[a] - xj[a]) * (xi[a] - xj[a]);
    } while (r2 >= 4 * h * h || r2 < 1e-6 * h * h);
    for (int a = 0; a < 3; ++a) {
      vi[a] = between(g, -5.0, 5.0);
      vj[a] = between(g, -5.0, 5.0);
    }
    const double rhoi = between(g, 1000, 3000), rhoj = between(g, 1000, 3000);
    const PairResult p = viscousPair(visc, k, m, xi, xj, vi, vj, rhoi, rhoj);
    // Momentum: the pair forces are equal and opposite bit for bit, because both sides use the
    // same Pi (symmetric in i, j) and g_ji = -g_ij exactly (negation is exact in IEEE).
    for (int a = 0; a < 3; ++a) EXPECT_EQ(m * p.ai[a] + m * p.aj[a], 0.0) << "pair " << n;
    // Work rate of the pair: m (a_i . v_i + a_j . v_j) = m a_i . v_ij = -m^2 Pi F (v_ij . x_ij)
    // with F < 0 and Pi > 0 when approaching: <= 0. Rounding cannot flip it: one product.
    double work = 0;
    for (int a = 0; a < 3; ++a) work += m * (p.ai[a] * vi[a] + p.aj[a] * vj[a]);
    const double scale = m * (std::abs(p.ai[0]) + std::abs(p.ai[1]) + std::abs(p.ai[2])) * 10.0;
    if (p.vdotx < 0) {
      ++approaching;
      // Allow the rounding of the sum of six products (a few ulps of |m a| |v|), not more.
      EXPECT_LE(work, 1e-13 * scale) << "pair " << n;
      EXPECT_LT(
          m * (p.ai[0] * (vi[0] - vj[0]) + p.ai[1] * (vi[1] - vj[1]) + p.ai[2] * (vi[2] - vj[2])),
          0.0)
          << "pair " << n;
    } else {
      ++receding;
      EXPECT_EQ(work, 0.0) << "receding pair " << n;  // Pi = 0 exactly
      for (int a = 0; a < 3; ++a) EXPECT_EQ(p.ai[a], 0.0);
    }
  }
  // Both branches exercised (random directions: about half each).
  EXPECT_GT(approaching, 4000);
  EXPECT_GT(receding, 4000);
}

TEST(ArtificialViscosity, MatchesMonaghanFormula) {
  // Pi = (-alpha c phi + beta phi^2) / rho_ij, phi = h v.x / (r^2 + eps h^2) (SPEC section 3).
  const ArtificialViscosity visc{1.0, 1.0, 0.01, 0.012, 50.0};
  const double vdotx = -0.003, r2 = 1e-4;
  const double phi = 0.012 * vdotx / (r2 + 0.01 * 0.012 * 0.012);
  const double expect = (-1.0 * 50.0 * phi + phi * phi) / 2000.0;
  EXPECT_NEAR(visc(vdotx, r2, 1500.0, 2500.0), expect, 1e-15 * expect);
  EXPECT_GT(expect, 0.0);
  EXPECT_EQ(visc(0.0, r2, 1500.0, 2500.0), 0.0);
  EXPECT_EQ(visc(1e-9, r2, 1500.0, 2500.0), 0.0);
}

TEST(PairSums, VelocityGradientOfLinearFieldHasTheRightSign) {
  // v = L0 x on a cubic lattice around an interior particle at the origin. The sum
  // sum_j V_j (v_j - v_i) (x) grad_i W_ij = L0 M with M_cb = sum_j V_j (x_j - x_i)_c (g_ij)_b,
  // and M = I up to the lattice quadrature error of the first moment of grad W (measured
  // 1.83e-2 on the diagonal for the cubic spline at h = 1.2 dp; tolerance 2.5e-2).
  // The seed's printed sign (v_i - v_j) would give -L0: the test fixes the sign (SPEC 3).
  const double L0[9] = {0.1, -0.7, 0.2, 0.7, -0.3, 0.5, 0.4, -0.5, 0.2};
  const double dp = 0.01;
  const CubicSpline k(1.2 * dp);
  const double vol = dp * dp * dp;
  PairSums sum;
  double M[9] = {0};
  for (int a = -3; a <= 3; ++a)
    for (int b = -3; b <= 3; ++b)
      for (int c = -3; c <= 3; ++c) {
        if (a == 0 && b == 0 && c == 0) continue;
        const double xj[3] = {a * dp, b * dp, c * dp};
        const double dx = -xj[0], dy = -xj[1], dz = -xj[2];  // x_ij = x_i - x_j, x_i = 0
        const double F = k.gradFactor(std::sqrt(dx * dx + dy * dy + dz * dz));
        double vj[3];
        for (int r = 0; r < 3; ++r)
          vj[r] = L0[3 * r] * xj[0] + L0[3 * r + 1] * xj[1] + L0[3 * r + 2] * xj[2];
        // v_ij = v_i - v_j = -v_j since v_i = L0 0 = 0.
        sum.velocityGradient(vol, -vj[0], -vj[1], -vj[2], F * dx, F * dy, F * dz);
        const double g[3] = {F * dx, F * dy, F * dz};
        for (int r = 0; r < 3; ++r)
          for (int s = 0; s < 3; ++s) M[3 * r + s] += vol * xj[r] * g[s];
      }
  for (int r = 0; r < 3; ++r)
    for (int s = 0; s < 3; ++s) {
      EXPECT_NEAR(M[3 * r + s], r == s ? 1.0 : 0.0, 2.5e-2) << r << s;
      double lm = 0;
      for (int c = 0; c < 3; ++c) lm += L0[3 * r + c] * M[3 * c + s];
      EXPECT_NEAR(sum.L[3 * r + s], lm, 1e-14) << r << s;  // exact algebra, rounding only
      EXPECT_NEAR(sum.L[3 * r + s], L0[3 * r + s], 2.5e-2 * std::abs(L0[3 * r + s])) << r << s;
    }
}

TEST(PairSums, ContinuityOfUniformCompression) {
  // v = -e x (uniform compression at rate e): drho/dt = -rho div v = 3 e rho. The sum
  // sum_j m_j v_ij . g_ij = rho0 e tr(M) ~ 3 e rho0 to the lattice error of M (2.5e-2).
  const double e = 0.2, rho0 = 2600, dp = 0.01;
  const CubicSpline k(1.2 * dp);
  PairSums sum;
  for (int a = -3; a <= 3; ++a)
    for (int b = -3; b <= 3; ++b)
      for (int c = -3; c <= 3; ++c) {
        const double dx = -a * dp, dy = -b * dp, dz = -c * dp;
        const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (r == 0) continue;
        const double F = k.gradFactor(r);
        // v_i = 0, v_j = -e x_j, so v_ij = e x_j = -e x_ij.
        sum.continuity(rho0 * dp * dp * dp, -e * dx, -e * dy, -e * dz, F * dx, F * dy, F * dz);
      }
  EXPECT_NEAR(sum.drho / (3 * e * rho0), 1.0, 2.5e-2);
}

}  // namespace
}  // namespace scree::solver
