// SPDX-License-Identifier: Apache-2.0
// The smoothing kernels against their defining properties (SPEC section 3): unit integral,
// partition of unity and zero gradient sum on a lattice, continuity at the branch points, and
// gradFactor(r) r = dW/dr. Every property runs over both kernels (typed tests).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "scree/solver/kernels.h"

namespace scree::solver {
namespace {

constexpr double kPi = std::numbers::pi;

// 4 pi int_lo^hi W(r) r^2 dr by composite Simpson with n (even) intervals.
template <class W>
double radialIntegral(const W& w, double lo, double hi, int n) {
  const double d = (hi - lo) / n;
  double s = 0;
  for (int k = 0; k <= n; ++k) {
    const double r = lo + k * d;
    const double c = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    s += c * w(r) * r * r;
  }
  return 4.0 * kPi * s * d / 3.0;
}
// Over the support, split at the cubic spline's branch point r = h so that each Simpson
// panel sees one polynomial.
template <class K>
double kernelIntegral(const K& k, int n) {
  auto w = [&](double r) { return k.value(r); };
  const double h = k.smoothingLength();
  return radialIntegral(w, 0.0, h, n) + radialIntegral(w, h, 2.0 * h, n);
}

struct LatticeSums {
  double w = 0;               // sum_j W(x_i - x_j) V_j
  std::array<double, 3> g{};  // sum_j grad_i W_ij V_j
};

// Sums over the simple cubic lattice x_j = dp (a, b, c), V_j = dp^3, for a particle at p.
template <class K>
LatticeSums latticeSums(const K& k, double dp, std::array<double, 3> p) {
  const int n = static_cast<int>(std::ceil(k.support() / dp)) + 2;
  const double v = dp * dp * dp;
  LatticeSums s;
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b)
      for (int c = -n; c <= n; ++c) {
        const double dx = p[0] - a * dp, dy = p[1] - b * dp, dz = p[2] - c * dp;
        const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        const double f = k.gradFactor(r);
        s.w += k.value(r) * v;
        s.g[0] += f * dx * v;
        s.g[1] += f * dy * v;
        s.g[2] += f * dz * v;
      }
  return s;
}

// Per-kernel lattice tolerances at the production ratios h/dp = 1.2 and 1.3 (SPEC section 6).
// A lattice sum is not exactly 1: it is a quadrature of the unit integral with nodes dp apart,
// and its error is a property of the kernel and h/dp. Measured worst over the probe points:
// cubic 5.6e-3 (h = 1.2 dp, cell centre), Wendland 1.75e-2 (h = 1.2 dp, lattice site; its
// narrower effective width makes it the rougher quadrature at equal h). The tolerances sit
// above those; a wrong normalisation (e.g. the 2-D alpha_d, or the misprint below) is O(1) off.
template <class K>
struct Tolerance;
template <>
struct Tolerance<CubicSpline> {
  static constexpr double sum = 1e-2;
  static constexpr double grad = 4e-2;  // |h sum gradW V|_1, measured 3.1e-2
};
template <>
struct Tolerance<WendlandC2> {
  static constexpr double sum = 2.5e-2;
  static constexpr double grad = 8e-2;  // measured 6.4e-2
};

template <class K>
class KernelTest : public ::testing::Test {};
using Kernels = ::testing::Types<CubicSpline, WendlandC2>;
TYPED_TEST_SUITE(KernelTest, Kernels);

constexpr std::array<double, 2> kRatios = {1.2, 1.3};  // h / dp

TYPED_TEST(KernelTest, IntegratesToOne) {
  for (const double h : {0.012, 1.0, 3.7}) {
    const TypeParam k(h);
    const double integral = kernelIntegral(k, 2000);
    // Simpson error with 2 x 2000 panels on a piecewise polynomial is ~1e-14; 1e-9 leaves room
    // for rounding and still catches any normalisation error.
    EXPECT_NEAR(integral, 1.0, 1e-9) << "h = " << h;
  }
}

TYPED_TEST(KernelTest, VanishesBeyondSupport) {
  const TypeParam k(0.5);
  EXPECT_DOUBLE_EQ(k.support(), 1.0);
  for (const double r : {1.0, 1.0 + 1e-12, 1.5, 10.0}) {
    EXPECT_EQ(k.value(r), 0.0) << r;
    EXPECT_EQ(k.gradFactor(r), 0.0) << r;
  }
  // Just inside the support the value tends to zero continuously: W ~ (2 - q)^3 or (2 - q)^4.
  EXPECT_LT(k.value(1.0 - 1e-6), 1e-15);
}

TYPED_TEST(KernelTest, GradFactorTimesRIsTheDerivative) {
  const double h = 1.3;
  const TypeParam k(h);
  // Scale of dW/dr, to make the tolerance relative.
  double scale = 0;
  for (int i = 1; i < 200; ++i)
    scale = std::max(scale, std::abs(k.gradFactor(i * 0.01 * h) * i * 0.01 * h));
  const double d = 1e-5 * h;
  for (int i = 1; i <= 1100; ++i) {
    const double r = i * 0.002 * h + 1e-4 * h;  // 0..2.2 h, off the branch points by 1e-4 h
    const double fd = (k.value(r + d) - k.value(r - d)) / (2.0 * d);
    // Central difference error d^2 W'''/6 ~ 1e-10 scale, rounding eps W / d ~ 1e-11: 1e-7.
    EXPECT_NEAR(k.gradFactor(r) * r, fd, 1e-7 * scale) << "r/h = " << r / h;
  }
  EXPECT_LT(k.gradFactor(1e-9), 0.0);  // W falls off from the centre
  EXPECT_TRUE(std::isfinite(k.gradFactor(0.0)));
}

TYPED_TEST(KernelTest, PartitionOfUnityOnLattice) {
  const double dp = 0.01;
  for (const double ratio : kRatios) {
    const TypeParam k(ratio * dp);
    for (const auto& p :
         {std::array<double, 3>{0, 0, 0}, std::array<double, 3>{0.3 * dp, 0.17 * dp, 0.41 * dp},
          std::array<double, 3>{0.5 * dp, 0.5 * dp, 0.5 * dp},
          std::array<double, 3>{0.25 * dp, 0, 0}}) {
      const LatticeSums s = latticeSums(k, dp, p);
      EXPECT_NEAR(s.w, 1.0, Tolerance<TypeParam>::sum) << "h/dp " << ratio << " p/dp " << p[0] / dp;
      // |h sum gradW V|_1: not zero off the symmetric points (see the next two tests).
      EXPECT_LT(std::abs(s.g[0]) + std::abs(s.g[1]) + std::abs(s.g[2]),
                Tolerance<TypeParam>::grad / k.smoothingLength())
          << "h/dp " << ratio;
    }
  }
}

TYPED_TEST(KernelTest, GradientSumVanishesAtSymmetricPoints) {
  const double dp = 0.01;
  for (const double ratio : kRatios) {
    const TypeParam k(ratio * dp);
    // On a lattice site and at a cell centre the lattice is point-symmetric about the particle:
    // the terms cancel pairwise, so only rounding remains (|gradW| V ~ 1/h, 300 terms).
    for (const auto& p :
         {std::array<double, 3>{0, 0, 0}, std::array<double, 3>{0.5 * dp, 0.5 * dp, 0.5 * dp}}) {
      const LatticeSums s = latticeSums(k, dp, p);
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(s.g[a] * k.smoothingLength(), 0.0, 1e-12);
    }
  }
}

// Off the lattice the gradient sum is not zero; it must be the gradient of the lattice sum
// (sum_j grad_i W_ij V_j = d/dx_i sum_j W_ij V_j), which ties gradFactor to value globally.
TYPED_TEST(KernelTest, GradientSumIsGradientOfLatticeSum) {
  const double dp = 0.01;
  const TypeParam k(1.2 * dp);
  const std::array<double, 3> p{0.3 * dp, 0.17 * dp, 0.41 * dp};
  const LatticeSums s = latticeSums(k, dp, p);
  const double d = 1e-6 * dp;
  for (int a = 0; a < 3; ++a) {
    auto plus = p, minus = p;
    plus[a] += d;
    minus[a] -= d;
    const double fd = (latticeSums(k, dp, plus).w - latticeSums(k, dp, minus).w) / (2.0 * d);
    // Rounding eps / d ~ 1e-10/dp dominates; the sums themselves are ~1e-2/h.
    EXPECT_NEAR(s.g[a], fd, 1e-6 / dp) << "axis " << a;
  }
}

TYPED_TEST(KernelTest, LatticeSumsConvergeAsHGrows) {
  // Away from the production ratios the quadrature error falls quickly: at h = 3 dp measured
  // 2.5e-5 (cubic) and 5.2e-5 (Wendland). A kernel with a subtly wrong shape would not converge.
  const double dp = 1.0;
  const TypeParam k(3.0 * dp);
  for (const auto& p : {std::array<double, 3>{0, 0, 0}, std::array<double, 3>{0.3, 0.17, 0.41},
                        std::array<double, 3>{0.5, 0.5, 0.5}}) {
    const LatticeSums s = latticeSums(k, dp, p);
    EXPECT_NEAR(s.w, 1.0, 1e-4);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(s.g[a] * k.smoothingLength(), 0.0, 1e-3);
  }
}

TEST(CubicSpline, ContinuousAtBranchPoints) {
  const double h = 1.0;
  const CubicSpline k(h);
  const double alpha = 3.0 / (2.0 * kPi);
  // Closed forms: W(0) = 2/3 alpha, W(h) = alpha/6 from both branches, W(2h) = 0.
  EXPECT_NEAR(k.value(0.0), 2.0 / 3.0 * alpha, 1e-15);
  const double e = 1e-9;
  for (const double q : {1.0, 2.0}) {
    // The value and dW/dr change by O(e) across q (C2 spline): allow 10 e times the scale.
    EXPECT_NEAR(k.value(q - e), k.value(q + e), 10 * e) << q;
    EXPECT_NEAR(k.gradFactor(q - e) * (q - e), k.gradFactor(q + e) * (q + e), 10 * e) << q;
  }
  EXPECT_NEAR(k.value(1.0), alpha / 6.0, 1e-15);
  // dW/dr at q = 1 is -alpha/2 (inner: -2q + 1.5 q^2; outer: -(2-q)^2/2).
  EXPECT_NEAR(k.gradFactor(1.0), -alpha / 2.0, 1e-15);
  EXPECT_NEAR(k.gradFactor(0.0), -2.0 * alpha, 1e-15);
}

TEST(WendlandC2, ClosedFormValues) {
  const WendlandC2 k(1.0);
  const double alpha = 21.0 / (16.0 * kPi);
  EXPECT_NEAR(k.value(0.0), alpha, 1e-15);
  EXPECT_NEAR(k.value(1.0), alpha * 3.0 / 16.0, 1e-15);  // (1/2)^4 * 3
  EXPECT_NEAR(k.gradFactor(0.0), -5.0 * alpha, 1e-15);
}

// The seed paper prints the cubic spline's first branch as 1.5 - q^2 + 0.5 q^3 (SPEC
// section 3). With the same alpha_d it jumps at q = 1 (1 vs 1/6 of alpha) and integrates to
// 6 (69/180 + 11/180) = 8/3, not 1: the misprint is what the tests above would catch.
TEST(CubicSpline, SeedMisprintDoesNotNormalise) {
  const double h = 1.0;
  const double alpha = 3.0 / (2.0 * kPi * h * h * h);
  auto misprint = [&](double r) {
    const double q = r / h;
    if (q < 1.0) return alpha * (1.5 - q * q + 0.5 * q * q * q);
    if (q < 2.0) return alpha * (2.0 - q) * (2.0 - q) * (2.0 - q) / 6.0;
    return 0.0;
  };
  // Branch by branch, the inner one evaluated by its own formula up to q = 1.
  auto inner = [&](double r) { return alpha * (1.5 - r * r + 0.5 * r * r * r); };
  const double integral =
      radialIntegral(inner, 0.0, h, 2000) + radialIntegral(misprint, h, 2.0 * h, 2000);
  EXPECT_NEAR(integral, 8.0 / 3.0, 1e-9);
  EXPECT_GT(std::abs(integral - 1.0), 1.0);
  EXPECT_NEAR(misprint(1.0 - 1e-12) - misprint(1.0 + 1e-12), alpha * 5.0 / 6.0, 1e-9);
  // The implemented kernel has no such jump.
  const CubicSpline k(h);
  EXPECT_NEAR(k.value(1.0 - 1e-12), k.value(1.0 + 1e-12), 1e-11);
}

}  // namespace
}  // namespace scree::solver
