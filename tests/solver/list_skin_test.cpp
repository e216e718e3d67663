// SPDX-License-Identifier: Apache-2.0
// The neighbour lists' skin (time.list_skin) decides how often the particles are sorted and
// the lists rebuilt, not which pairs act: a pair acts while it is within the kernel's support,
// and a list built within support * (1 + skin) holds every such pair until the next rebuild
// (run_parameters.h). So two skins give the same motion but for the rounding of sums taken
// in another order.
#include <gtest/gtest.h>

#include <algorithm>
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

// A 5 x 5 x 5 block of sand dropped 2 cm onto a Coulomb floor, gravity tilted 20 deg so that
// it lands and slides: every particle's position (by id) after 0.12 s.
std::vector<double> dropABlock(double skin) {
  const double dp = 0.01;
  RunParameters p = baseParameters(dp, DensityModel::continuity);
  p.material.model = YieldModel::mohr_coulomb;
  p.boundary_model = WallModel::coulomb;
  p.wall_friction_angle = 10 * std::numbers::pi / 180;
  p.gravity = {9.81 * std::sin(20 * std::numbers::pi / 180), 0,
               -9.81 * std::cos(20 * std::numbers::pi / 180)};
  p.list_skin = skin;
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
  Solver solver(p, set);
  while (solver.time() < 0.12) solver.step();
  const auto at = indexById(set);
  std::vector<double> x;
  for (std::size_t id = 0; id < set.size(); ++id)
    for (int a = 0; a < 3; ++a) x.push_back(set.f64(field::kPosition, a)[at[id]]);
  return x;
}

// The block falls 2 cm, lands and slides; its particles end within 1e-11 m of each other's
// run (4e-14 m measured; rounding: the two runs take their sums in other orders after the
// rebuilds). A list that missed pairs would move them by millimetres.
TEST(WholeRun, AListSkinChangesTheMotionOnlyByRounding) {
  const std::vector<double> thin = dropABlock(0.1), thick = dropABlock(0.3);
  ASSERT_EQ(thin.size(), thick.size());
  double largest = 0;
  for (std::size_t c = 0; c < thin.size(); ++c)
    largest = std::max(largest, std::abs(thin[c] - thick[c]));
  EXPECT_LT(largest, 1e-11) << "the largest difference of a coordinate, m";
}

}  // namespace
}  // namespace scree::solver
