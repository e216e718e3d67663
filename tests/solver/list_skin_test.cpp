// SPDX-License-Identifier: Apache-2.0
// The neighbour lists' skin (time.list_skin) decides how often the particles are sorted and
// the lists rebuilt, not which pairs act: a pair acts while it is within the kernel's support,
// and a list built within support * (1 + skin) holds every such pair until the next rebuild
// (run_parameters.h). So two skins give the same motion but for the rounding of sums taken
// in another order.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"
#include "scree/solver/solver.h"
#include "solver_fixture.h"

namespace scree::solver {
namespace {

using test::addParticle;
using test::baseParameters;
using test::indexById;
using test::latticeMass;

struct Drop {
  std::vector<double> x;   // every particle's position (by id) at the end
  double first_dt = 0;     // the first step's, s
  double first_speed = 0;  // the sand's largest speed at the start, m/s
  double support = 0;
};

// A 5 x 5 x 5 block of sand dropped 2 cm onto a Coulomb floor, gravity tilted 20 deg so that
// it lands and slides, from rest or thrown at `velocity`: every particle's position (by id)
// after `end` seconds.
Drop dropABlock(double skin, Integrator integrator = Integrator::predictor_corrector,
                std::array<double, 3> velocity = {0, 0, 0}, double end = 0.12) {
  const double dp = 0.01;
  RunParameters p = baseParameters(dp, DensityModel::continuity);
  p.material.model = YieldModel::mohr_coulomb;
  p.boundary_model = WallModel::coulomb;
  p.wall_friction_angle = 10 * std::numbers::pi / 180;
  p.gravity = {9.81 * std::sin(20 * std::numbers::pi / 180), 0,
               -9.81 * std::cos(20 * std::numbers::pi / 180)};
  p.list_skin = skin;
  p.integrator = integrator;
  if (integrator == Integrator::leapfrog) p.cfl = 0.4;  // the stake cases' (docs/speed.md)
  ParticleSet set;
  addStandardFields(set);
  const double mass = latticeMass(p);
  for (int i = -6; i <= 12; ++i)
    for (int j = -4; j <= 8; ++j)
      for (int k = 0; k < 3; ++k) addParticle(set, p, mass, i * dp, j * dp, -(k + 0.5) * dp, kWall);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k)
        addParticle(set, p, mass, i * dp, j * dp, (k + 0.5) * dp + 0.02, kSand);
  for (std::size_t i = 0; i < set.size(); ++i)
    if (set.i32(field::kKind)[i] == kSand)
      for (int a = 0; a < 3; ++a) set.f64(field::kVelocity, a)[i] = velocity[a];
  Drop d;
  d.support = p.kernelSupportRadius();
  d.first_speed = std::hypot(velocity[0], velocity[1], velocity[2]);
  Solver solver(p, set);
  solver.step();
  d.first_dt = solver.lastStats().dt;
  while (solver.time() < end) solver.step();
  const auto at = indexById(set);
  for (std::size_t id = 0; id < set.size(); ++id)
    for (int a = 0; a < 3; ++a) d.x.push_back(set.f64(field::kPosition, a)[at[id]]);
  return d;
}

double largestDifference(const Drop& a, const Drop& b) {
  EXPECT_EQ(a.x.size(), b.x.size());
  double largest = 0;
  for (std::size_t c = 0; c < std::min(a.x.size(), b.x.size()); ++c)
    largest = std::max(largest, std::abs(a.x[c] - b.x[c]));
  return largest;
}

// The block falls 2 cm, lands and slides; its particles end within 1e-11 m of each other's
// run (4e-14 m measured; rounding: the two runs take their sums in other orders after the
// rebuilds). A list that missed pairs would move them by millimetres.
TEST(WholeRun, AListSkinChangesTheMotionOnlyByRounding) {
  EXPECT_LT(largestDifference(dropABlock(0.1), dropABlock(0.3)), 1e-11)
      << "the largest difference of a coordinate, m";
}

// Two 5 x 5 x 5 blocks of sand 3 dp apart thrown at each other at 4 m/s each (no walls, no
// gravity), leapfrog at cfl 0.4: every particle's position (by id) after 10 ms, when they
// have met and pressed into each other.
Drop collideTwoBlocks(double skin) {
  const double dp = 0.01;
  RunParameters p = baseParameters(dp, DensityModel::continuity);
  p.material.model = YieldModel::mohr_coulomb;
  p.list_skin = skin;
  p.integrator = Integrator::leapfrog;
  p.cfl = 0.4;
  ParticleSet set;
  addStandardFields(set);
  const double mass = latticeMass(p);
  for (int b = 0; b < 2; ++b)
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j)
        for (int k = 0; k < 5; ++k) {
          addParticle(set, p, mass, (i + 8 * b) * dp, j * dp, k * dp, kSand);
          set.f64(field::kVelocity, 0)[set.size() - 1] = b == 0 ? 4.0 : -4.0;
        }
  Drop d;
  d.support = p.kernelSupportRadius();
  d.first_speed = 4.0;
  Solver solver(p, set);
  solver.step();
  d.first_dt = solver.lastStats().dt;
  while (solver.time() < 0.01) solver.step();
  const auto at = indexById(set);
  for (std::size_t id = 0; id < set.size(); ++id)
    for (int a = 0; a < 3; ++a) d.x.push_back(set.f64(field::kPosition, a)[at[id]]);
  return d;
}

// The leapfrog rebuilds the lists on the coming step's own travel (its dt |v^n+1/2|), so its
// steps may move a particle further than the predictor-corrector's bound (0.0125 support): a
// block thrown at 4 m/s (Mach 0.08) at cfl 0.4 takes steps of 0.015 support, above it, and the
// thin skin's lists must still hold every pair: the same motion as the thick skin's to
// rounding (a missed pair would move the grains by millimetres).
TEST(WholeRun, TheLeapfrogsListsHoldEveryPairOnItsOwnTravel) {
  const std::array<double, 3> thrown{3.2, 0, -2.4};
  const Drop thin = dropABlock(0.05, Integrator::leapfrog, thrown, 0.03);
  const Drop thick = dropABlock(0.3, Integrator::leapfrog, thrown, 0.03);
  EXPECT_GT(thin.first_dt * thin.first_speed, 0.0125 * thin.support)
      << "the step did not outrun the predictor-corrector's bound: the test checks nothing new";
  EXPECT_LT(largestDifference(thin, thick), 1e-11) << "the largest difference of a coordinate, m";
  // Sand closing on sand at twice that speed, a pair closing by both particles' travel, at the
  // smallest skin: 5.2e-11 m measured (the impact amplifies the rounding); with a rule that
  // left out the coming step's travel, pairs entering the support's edge are missed for a
  // step: 2.4e-9 m.
  const Drop a = collideTwoBlocks(0.05), b = collideTwoBlocks(0.3);
  EXPECT_GT(a.first_dt * a.first_speed, 0.0125 * a.support);
  EXPECT_LT(largestDifference(a, b), 5e-10) << "two blocks: the largest difference, m";
}

}  // namespace
}  // namespace scree::solver
