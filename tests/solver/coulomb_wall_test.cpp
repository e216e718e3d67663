// SPDX-License-Identifier: Apache-2.0
// The Coulomb wall's push at a thin wall: a stake one particle across (a vertical line of
// wall particles) whose stored normal is one face's (+x), and a compressed sand grain beside
// it along y. The walls' pressure force on the grain points away from the stake, along +y;
// the push must keep it (coulomb_wall.h: the normal is -sum_j V_j grad W_ij at the grain).
// Projected on the stored normal, it was dropped as "tangential", and grains caught between
// one-particle stakes closed in on them until they were thrown out above the free-fall
// speed (docs/accuracy.md, stake rows).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>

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

struct Push {
  double vx = 0, vy = 0, vz = 0;  // the grain's velocity after one step from rest
};

// offset: where the grain sits from the stake's line, in dp (y, z): beside its middle.
Push pushBesideAStake(double offset_y) {
  const double dp = 0.01;
  RunParameters p = baseParameters(dp, DensityModel::continuity);
  p.material.model = YieldModel::elastic;
  p.boundary_model = WallModel::coulomb;
  p.wall_friction_angle = 0;  // no friction: the push alone
  ParticleSet set;
  addStandardFields(set);
  const double mass = latticeMass(p);
  for (int k = 0; k < 9; ++k) {
    addParticle(set, p, mass, 0, 0, k * dp, kWall);
    set.f64(field::kNormal, 0)[set.size() - 1] = 1.0;  // the stake's upstream face
  }
  addParticle(set, p, mass, 0, offset_y * dp, 4 * dp, kSand);
  const std::size_t grain = set.size() - 1;
  set.f64(field::kDensity)[grain] = 1.01 * p.material.density;  // compressed: P = 0.01 K
  Solver solver(p, set);
  solver.step();
  const std::size_t at = indexById(set)[grain];
  return {set.f64(field::kVelocity, 0)[at], set.f64(field::kVelocity, 1)[at],
          set.f64(field::kVelocity, 2)[at]};
}

// Away from the stake, along the line that joins them (+y), and nothing along the stored
// normal (x) or along the stake (z, by the symmetry of the line about the grain): 1e-9 of the
// push for rounding.
TEST(CoulombWall, AGrainBesideAOneParticleStakeIsPushedAwayFromIt) {
  const Push v = pushBesideAStake(0.9);
  EXPECT_GT(v.vy, 0.0) << "the grain was not pushed away from the stake";
  EXPECT_NEAR(v.vx, 0.0, 1e-9 * std::abs(v.vy));
  EXPECT_NEAR(v.vz, 0.0, 1e-9 * std::abs(v.vy));
}

// The mirror image of the scene (the grain at -y) gets the mirror image of the push.
TEST(CoulombWall, ThePushBesideAStakeIsSymmetric) {
  const Push plus = pushBesideAStake(0.9), minus = pushBesideAStake(-0.9);
  EXPECT_NEAR(plus.vy, -minus.vy, 1e-12 * std::abs(plus.vy));
}

// The load by wall that sphrun records every step (Solver::wallForceByWall, which gives a
// sand particle's whole reaction to its wall where all its walls share one id) against the
// frames' per-particle wall_force summed by wall (the reactions shared by kernel weight): a
// block of sand in the corner of a floor (wall 0) and a side wall (wall 1), gravity tilted
// against the side, with friction, so that grains touch one wall, the other, or both. The
// same forces in another order: 1e-9 of the weight.
TEST(CoulombWall, TheLoadByWallIsTheSumOfTheWallParticlesReactions) {
  const double dp = 0.01;
  RunParameters p = baseParameters(dp, DensityModel::continuity);
  p.boundary_model = WallModel::coulomb;
  p.wall_friction_angle = 0.4;
  p.wall_names = {"floor", "side"};
  p.gravity = {-4.0, 0, -9.0};
  ParticleSet set;
  addStandardFields(set);
  set.addField({std::string(field::kWallForce), FieldType::Float64, 3, "N", true, false});
  const double mass = latticeMass(p);
  for (int i = -3; i < 10; ++i)
    for (int j = -3; j < 10; ++j)
      for (int k = -3; k < 8; ++k) {
        const bool floor = k < 0, side = i < 0 && !floor;
        const bool sand = !floor && !side && i < 6 && j >= 0 && j < 6 && k < 6;
        if (!floor && !side && !sand) continue;
        addParticle(set, p, mass, (i + 0.5) * dp, (j + 0.5) * dp, (k + 0.5) * dp,
                    sand ? kSand : kWall);
        if (side) set.i32(field::kWallId)[set.size() - 1] = 1;
      }
  Solver solver(p, set);
  for (int s = 0; s < 60; ++s) solver.step();
  const auto by_wall = solver.wallForceByWall();
  solver.updateDerivedFields();
  double summed[2][3] = {};
  const auto wall = set.i32(field::kWallId);
  for (std::size_t i = 0; i < set.size(); ++i)
    if (set.i32(field::kKind)[i] != kSand)
      for (int c = 0; c < 3; ++c) summed[wall[i]][c] += set.f64(field::kWallForce, c)[i];
  const double weight = 36 * 6 * mass * std::sqrt(4.0 * 4.0 + 9.0 * 9.0);
  ASSERT_EQ(by_wall.size(), 2u);
  for (int w = 0; w < 2; ++w)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(by_wall[static_cast<std::size_t>(w)][static_cast<std::size_t>(c)], summed[w][c],
                  1e-9 * weight)
          << p.wall_names[static_cast<std::size_t>(w)] << " component " << c;
  // Not vacuous: each wall carries a good part of the weight.
  EXPECT_LT(summed[0][2], -0.2 * weight);
  EXPECT_LT(summed[1][0], -0.1 * weight);
}

}  // namespace
}  // namespace scree::solver
