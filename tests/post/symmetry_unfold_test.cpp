// SPDX-License-Identifier: Apache-2.0
// sphpost's whole scene from a run of one side of its symmetry planes (post/symmetry_unfold.h):
// the solver's ghosts left out, each particle and its images across both planes, and a wall's
// load doubled along the planes, cancelled across them.
#include "scree/post/symmetry_unfold.h"

#include <gtest/gtest.h>

#include "scree/core/mirror_images.h"

namespace scree::post::test {
namespace {

TEST(SymmetryUnfold, AQuarterRunBecomesTheWholeSceneWithoutItsGhosts) {
  RunParameters params;
  params.symmetry_planes = {{0, 0.0, 1}, {1, 0.0, 1}};
  ParticleSet set;
  addStandardFields(set);
  set.addField({std::string(field::kMirrorOf), FieldType::Int32, 1, "", true, true});
  set.resize(2);
  set.f64(field::kPosition, 0)[0] = 0.01, set.f64(field::kPosition, 1)[0] = 0.03;
  set.f64(field::kMass)[0] = 0.5;
  set.f64(field::kPosition, 0)[1] = -0.01;  // the solver's image of particle 0
  set.i32(field::kMirrorOf)[0] = -1, set.i32(field::kMirrorOf)[1] = 0;
  set.i32(field::kId)[1] = mirrorIdOffset(0);
  unfoldSymmetry(params, set);
  ASSERT_EQ(set.size(), 4u);
  double mass = 0, sx = 0, sy = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    mass += set.f64(field::kMass)[i];
    sx += set.f64(field::kPosition, 0)[i];
    sy += set.f64(field::kPosition, 1)[i];
    EXPECT_DOUBLE_EQ(std::abs(set.f64(field::kPosition, 0)[i]), 0.01);
    EXPECT_DOUBLE_EQ(std::abs(set.f64(field::kPosition, 1)[i]), 0.03);
  }
  EXPECT_DOUBLE_EQ(mass, 2.0);
  for (const auto m : set.i32(field::kMirrorOf)) EXPECT_EQ(m, -1);  // all of the whole scene
  EXPECT_DOUBLE_EQ(sx, 0.0);                                        // the mass centre on the axis
  EXPECT_DOUBLE_EQ(sy, 0.0);
}

TEST(SymmetryUnfold, ALoadDoublesAlongThePlaneAndCancelsAcrossIt) {
  RunParameters params;
  params.symmetry_planes = {{1, 0.0, -1}};
  io::LoadSeries loads;
  loads.walls = {"stakes"};
  loads.time = {0.1};
  loads.step = {10};
  loads.force = {{io::Force{3.0, 0.7, -2.0}}};
  unfoldSymmetry(params, loads);
  EXPECT_EQ(loads.force[0][0][0], 6.0);
  EXPECT_EQ(loads.force[0][0][1], 0.0);
  EXPECT_EQ(loads.force[0][0][2], -4.0);
}

// A slab (plane strain: two facing planes across y) stays folded: the slab is the scene, of
// its own width; a third plane across x still unfolds, and the loads double only along it.
TEST(SymmetryUnfold, ASlabStaysFoldedAndItsLoadsAreItsOwnWidths) {
  RunParameters params;
  params.symmetry_planes = {{0, 0.0, 1}, {1, 0.0, 1}, {1, 0.015, -1}};
  ParticleSet set;
  addStandardFields(set);
  set.resize(1);
  set.f64(field::kPosition, 0)[0] = 0.01, set.f64(field::kPosition, 1)[0] = 0.005;
  unfoldSymmetry(params, set);
  ASSERT_EQ(set.size(), 2u);  // itself and its image across x = 0 only
  EXPECT_DOUBLE_EQ(set.f64(field::kPosition, 0)[1], -0.01);
  EXPECT_DOUBLE_EQ(set.f64(field::kPosition, 1)[1], 0.005);
  io::LoadSeries loads;
  loads.walls = {"floor"};
  loads.time = {0.1};
  loads.step = {10};
  loads.force = {{io::Force{3.0, 0.7, -2.0}}};
  unfoldSymmetry(params, loads);
  EXPECT_EQ(loads.force[0][0][0], 0.0);  // across x = 0: cancels
  EXPECT_EQ(loads.force[0][0][1], 1.4);  // along x's plane, across the slab's: doubled only once
  EXPECT_EQ(loads.force[0][0][2], -4.0);
}

}  // namespace
}  // namespace scree::post::test
