// SPDX-License-Identifier: Apache-2.0
// Sleeping sand (time.sleep_speed, solver_sleep.cpp): a pile at rest on a Coulomb floor falls
// asleep, a block dropped onto it wakes it where it lands, and the end state is the
// always-awake run's within 1 %.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "scree/core/particle_set.h"
#include "scree/solver/solver.h"
#include "solver_fixture.h"

namespace scree::solver {
namespace {

RunParameters pileParameters(double sleep_speed,
                             Integrator integrator = Integrator::predictor_corrector) {
  RunParameters p = test::baseParameters(0.01, DensityModel::continuity);
  p.boundary_model = WallModel::coulomb;
  p.wall_friction_angle = 25 * std::numbers::pi / 180;
  p.wall_names = {"floor"};
  p.material.model = YieldModel::mohr_coulomb;
  p.material.youngs_modulus = 1e6;
  p.density_diffusion = 0.1;
  resolveStiffness(p);
  p.gravity = {0, 0, -9.81};
  p.sleep_speed = sleep_speed;
  p.sleep_hold = 0.05;
  p.integrator = integrator;
  return p;
}

// A pile 16 x 8 x 4 sites at rest in an open box, and a block of 3 x 3 x 3 sites 0.1 m above
// its top over one end; ids: the pile first.
ParticleSet pileAndBlock(const RunParameters& p, std::size_t& pile) {
  const double dp = p.particle_spacing, m = test::latticeMass(p);
  ParticleSet set;
  addStandardFields(set);
  // The pile starts at rest under its weight: sigma_v = -rho0 g d at depth d, sigma_h = K0
  // sigma_v (K0 = nu / (1 - nu)), the density that carries its pressure.
  const double rho0 = p.material.density, g = 9.81, top = 4 * dp;
  const double k0 = p.material.poisson_ratio / (1 - p.material.poisson_ratio);
  for (int k = 0; k < 4; ++k)
    for (int j = -4; j < 4; ++j)
      for (int i = -8; i < 8; ++i) {
        const double z = (k + 0.5) * dp, sv = rho0 * g * (top - z);
        test::addParticle(set, p, m, (i + 0.5) * dp, (j + 0.5) * dp, z, kSand);
        const std::size_t n = set.size() - 1;
        const double pressure = sv * (1 + 2 * k0) / 3;
        set.f64(field::kDensity)[n] = rho0 * (1 + pressure / p.bulk_modulus);
        set.f64(field::kDeviatoricStress, 0)[n] = sv * (1 - k0) / 3;
        set.f64(field::kDeviatoricStress, 1)[n] = sv * (1 - k0) / 3;
        set.f64(field::kDeviatoricStress, 2)[n] = -sv * (2 - 2 * k0) / 3;
      }
  pile = set.size();
  for (int k = 0; k < 3; ++k)
    for (int j = -1; j < 2; ++j)
      for (int i = 3; i < 6; ++i)
        test::addParticle(set, p, m, (i + 0.5) * dp, (j + 0.5) * dp, 0.14 + (k + 0.5) * dp, kSand);
  // An open box: its floor (3 layers under z = 0) and sides (3 layers round the pile, to
  // z = 0.08 m), so the pile is at rest until the block lands.
  for (int k = -3; k < 8; ++k)
    for (int j = -7; j < 7; ++j)
      for (int i = -11; i < 11; ++i)
        if (k < 0 || i < -8 || i >= 8 || j < -4 || j >= 4)
          test::addParticle(set, p, m, (i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp, kWall);
  return set;
}

// Largest |x_a - x_b| over the sand, matched by id, m.
double worstPositionDifference(const ParticleSet& a, const ParticleSet& b) {
  const auto ia = test::indexById(a), ib = test::indexById(b);
  double worst = 0;
  for (std::size_t id = 0; id < a.size(); ++id) {
    const std::size_t i = ia[id], j = ib[id];
    if (a.i32(field::kKind)[i] != kSand) continue;
    double d2 = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = a.f64(field::kPosition, c)[i] - b.f64(field::kPosition, c)[j];
      d2 += d * d;
    }
    worst = std::max(worst, std::sqrt(d2));
  }
  return worst;
}

// Mean height of the sand with ids in [from, to), m.
double meanHeight(const ParticleSet& set, std::size_t from, std::size_t to) {
  const auto at = test::indexById(set);
  double z = 0;
  for (std::size_t id = from; id < to; ++id) z += set.f64(field::kPosition, 2)[at[id]];
  return z / static_cast<double>(to - from);
}

// The pile (512 sand) sleeps within the hold after the start (it is at rest in its box), the
// block lands at about 0.14 s and wakes it, the pile settles again and partly sleeps; at
// 0.4 s every grain is where the always-awake run has it to 0.1 dp, and the mean heights of
// the pile and of the block agree to 1 %. Measured: 512 of 512 asleep at 0.1 s, none at
// 0.15 s; the worst grain 0.025 dp off, the mean height 6e-6 m (0.03 %).
void expectSleepThenWakeAsTheAwakeRun(Integrator integrator) {
  std::size_t pile = 0;
  const RunParameters awake_p = pileParameters(0, integrator),
                      sleep_p = pileParameters(0.005, integrator);
  ParticleSet awake = pileAndBlock(awake_p, pile), sleepy = pileAndBlock(sleep_p, pile);
  const std::size_t sand = pile + 27;
  Solver a(awake_p, awake), s(sleep_p, sleepy);
  std::size_t asleep_before_hit = 0, asleep_after_hit = sand;
  while (s.time() < 0.4) {
    s.step();
    if (s.time() < 0.12) asleep_before_hit = std::max(asleep_before_hit, s.sleepingParticles());
    if (s.time() > 0.15 && s.time() < 0.2)
      asleep_after_hit = std::min(asleep_after_hit, s.sleepingParticles());
  }
  while (a.time() < s.time()) a.step();
  const double dp = sleep_p.particle_spacing;
  const double worst = worstPositionDifference(awake, sleepy);
  const double pile_a = meanHeight(awake, 0, pile), pile_s = meanHeight(sleepy, 0, pile);
  const double block_a = meanHeight(awake, pile, sand), block_s = meanHeight(sleepy, pile, sand);
  std::printf(
      "asleep before the hit %zu of %zu pile grains, fewest after it %zu; at %.3f s the worst "
      "grain %.3g dp off, mean heights pile %.6f / %.6f m, block %.6f / %.6f m (awake / "
      "sleeping); force passes %.2f s awake, %.2f s sleeping\n",
      asleep_before_hit, pile, asleep_after_hit, s.time(), worst / dp, pile_a, pile_s, block_a,
      block_s, a.phaseSeconds().forces, s.phaseSeconds().forces);
  EXPECT_GE(asleep_before_hit, pile * 9 / 10);  // the pile at rest sleeps
  EXPECT_LT(asleep_after_hit, pile / 2);        // the block wakes it
  EXPECT_LT(worst, 0.1 * dp);
  EXPECT_NEAR(pile_s, pile_a, 0.01 * pile_a);
  EXPECT_NEAR(block_s, block_a, 0.01 * block_a);
}

TEST(Sleep, APileSleepsWakesWhenHitAndEndsAsTheAwakeRun) {
  expectSleepThenWakeAsTheAwakeRun(Integrator::predictor_corrector);
}

// The leapfrog carries a half-step state: a sleeper's is set to rest (solver_sleep.cpp).
TEST(Sleep, TheLeapfrogsPileSleepsWakesWhenHitAndEndsAsTheAwakeRun) {
  expectSleepThenWakeAsTheAwakeRun(Integrator::leapfrog);
}

// Sleeping is decided on the particles' own fields at each sort: the same bits on one and two
// threads, and a run restarted from a copy of its particles (a checkpoint: asleep and
// quiet_since travel with them) with fresh lists takes the same steps as the run left alone.
TEST(Sleep, TheSameBitsOnOneAndTwoThreadsAndAfterARestart) {
  std::size_t pile = 0;
  const RunParameters p = pileParameters(0.005);
  const auto run = [&](int threads, ParticleSet& set, int steps) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    Solver solver(p, set);
    for (int k = 0; k < steps; ++k) solver.step();
    omp_set_num_threads(before);
    return solver.time();
  };
  ParticleSet one = pileAndBlock(p, pile), two = pileAndBlock(p, pile);
  run(1, one, 2500);
  run(2, two, 2500);
  EXPECT_EQ(worstPositionDifference(one, two), 0.0);
  // The restart: 1,500 steps, a copy, 1,000 more on both.
  ParticleSet whole = pileAndBlock(p, pile);
  Solver solver(p, whole);
  for (int k = 0; k < 1500; ++k) solver.step();
  ParticleSet copy = whole;
  const double time = solver.time();
  const long step = solver.stepCount();
  solver.rebuildListsNextStep();
  for (int k = 0; k < 1000; ++k) solver.step();
  Solver restarted(p, copy);
  restarted.setClock(time, step);
  for (int k = 0; k < 1000; ++k) restarted.step();
  EXPECT_GT(copy.size(), 0u);
  EXPECT_EQ(worstPositionDifference(whole, copy), 0.0);
}

}  // namespace
}  // namespace scree::solver
