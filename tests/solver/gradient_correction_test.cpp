// SPDX-License-Identifier: Apache-2.0
// The kernel gradient correction of the velocity gradient (stress.gradient_correction; Bonet
// & Lok 1999, Comput. Methods Appl. Mech. Engrg. 180, 97-115): a linear velocity field's
// gradient is exact with it, at a free surface as inside, where the plain SPH sum gives about
// half the normal derivative at the surface; and through one solver step, the top of a
// sheared block takes the stress rate G gamma of the closed form (Hooke, Jaumann at S = 0).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>

#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"
#include "scree/solver/kernels.h"
#include "scree/solver/pair_physics.h"
#include "scree/solver/solver.h"
#include "solver_fixture.h"

namespace scree::solver {
namespace {

using test::addParticle;
using test::baseParameters;
using test::indexById;
using test::latticeMass;

constexpr double kDp = 0.01;
constexpr double kH = 1.2 * kDp;

// A velocity field v = A x, A not symmetric (shear, stretch and spin together), 1/s.
constexpr double kA[9] = {0.3, 1.1, -0.4, 0.2, -0.5, 0.9, -0.7, 0.6, 0.8};

struct Sums {
  std::array<double, 9> L{};  // sum_j V (v_j - v_i) (x) grad_i W, row-major
  std::array<double, 6> M{};  // sum_j V (x_j - x_i) (x) grad_i W, xx yy zz xy yz zx
};

// The sums at the origin over lattice neighbours (i, j, k) dp with k <= top (top 0: the
// origin is on a free surface facing +z; top 3: the support is full).
Sums sumsAtOrigin(int top) {
  const CubicSpline kernel(kH);
  const double volume = kDp * kDp * kDp;
  Sums s;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= top; ++k) {
        const double x[3] = {i * kDp, j * kDp, k * kDp};
        const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        if (r == 0 || r >= kernel.support()) continue;
        const double F = kernel.gradFactor(r);
        const double g[3] = {-F * x[0], -F * x[1], -F * x[2]};  // grad_i W, x_i - x_j = -x
        for (int a = 0; a < 3; ++a) {
          const double dv = kA[3 * a] * x[0] + kA[3 * a + 1] * x[1] + kA[3 * a + 2] * x[2];
          for (int b = 0; b < 3; ++b)
            s.L[static_cast<std::size_t>(3 * a + b)] += volume * dv * g[b];
        }
        const double xx[6] = {x[0] * g[0], x[1] * g[1], x[2] * g[2],
                              x[0] * g[1], x[1] * g[2], x[2] * g[0]};
        for (int c = 0; c < 6; ++c) s.M[static_cast<std::size_t>(c)] += volume * xx[c];
      }
  return s;
}

bool correct(Sums& s) {
  return correctGradient([&](int c) -> double& { return s.L[static_cast<std::size_t>(c)]; },
                         [&](int c) { return s.M[static_cast<std::size_t>(c)]; });
}

TEST(GradientCorrection, ALinearFieldsGradientIsExactAtAFreeSurface) {
  Sums s = sumsAtOrigin(0);
  // Uncorrected, the derivatives along the surface normal come out at about half.
  EXPECT_LT(s.L[2] / kA[2], 0.75);
  EXPECT_GT(s.L[2] / kA[2], 0.25);
  EXPECT_NEAR(s.M[2], 0.5, 0.1);
  ASSERT_TRUE(correct(s));
  for (int c = 0; c < 9; ++c) EXPECT_NEAR(s.L[static_cast<std::size_t>(c)], kA[c], 1e-12) << c;
}

TEST(GradientCorrection, InsideTheMomentIsAboutTheIdentityAndTheGradientExact) {
  Sums s = sumsAtOrigin(3);
  // On the lattice at h = 1.2 dp the sum is 0.982, not 1: even inside, the plain gradient is
  // 1.8 % short, which the correction also removes.
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.M[static_cast<std::size_t>(c)], 0.982, 0.001);
  for (int c = 3; c < 6; ++c) EXPECT_NEAR(s.M[static_cast<std::size_t>(c)], 0.0, 1e-12);
  ASSERT_TRUE(correct(s));
  for (int c = 0; c < 9; ++c) EXPECT_NEAR(s.L[static_cast<std::size_t>(c)], kA[c], 1e-12) << c;
}

// A grain with a single neighbour: M is rank one (det 0), the gradient is left alone.
TEST(GradientCorrection, AGrainWithOneNeighbourIsLeftUncorrected) {
  Sums s;
  s.L = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  s.M = {0.3, 0, 0, 0, 0, 0};
  EXPECT_FALSE(correct(s));
  for (int c = 0; c < 9; ++c) EXPECT_EQ(s.L[static_cast<std::size_t>(c)], c + 1.0);
}

// A block 11 x 11 x 6 sheared as v_x = gamma z, stress-free and elastic, one step: the rate of
// S_xz is 2 G D_xz = G gamma everywhere (the Jaumann terms vanish at S = 0). At the top's
// centre the plain sum sees half the support and gives about half that; corrected, it gives
// G gamma to within the step's own change of the field (1 %).
double topShearRateOverClosedForm(bool correction) {
  RunParameters p = baseParameters(kDp, DensityModel::continuity);
  p.material.model = YieldModel::elastic;
  p.gradient_correction = correction;
  p.viscosity_alpha = 0;
  ParticleSet set;
  addStandardFields(set);
  const double mass = latticeMass(p);
  const double gamma = 1.0;  // 1/s
  constexpr int kN = 11, kLayers = 6;
  for (int k = 0; k < kLayers; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        const double z = (k + 0.5) * kDp;
        addParticle(set, p, mass, (i + 0.5) * kDp, (j + 0.5) * kDp, z, kSand);
        set.f64(field::kVelocity, 0)[set.size() - 1] = gamma * z;
      }
  const std::size_t top = static_cast<std::size_t>(((kLayers - 1) * kN + kN / 2) * kN + kN / 2);
  Solver solver(p, set);
  solver.step();
  const double sxz = set.f64(field::kDeviatoricStress, 5)[indexById(set)[top]];
  return sxz / (p.shear_modulus * gamma * solver.lastStats().dt);
}

TEST(GradientCorrection, TheTopOfAShearedBlockTakesTheClosedFormStressRate) {
  const double plain = topShearRateOverClosedForm(false);
  const double corrected = topShearRateOverClosedForm(true);
  EXPECT_LT(plain, 0.75) << "the plain sum at the free surface";
  EXPECT_NEAR(corrected, 1.0, 0.01);
}

}  // namespace
}  // namespace scree::solver
