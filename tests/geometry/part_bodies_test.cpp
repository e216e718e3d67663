// SPDX-License-Identifier: Apache-2.0
// thinnestBody (the pre-flight's resolution check) on lattice sets whose thinnest body is
// known by construction: boxes n particles across, two bodies apart, a slab tilted 45 deg.
#include <gtest/gtest.h>

#include <cmath>

#include "scree/geometry/scene_builder.h"

namespace scree::geometry {
namespace {

constexpr double kDp = 0.01;

void addBox(std::vector<LatticePoint>& pts, int nx, int ny, int nz, double x0) {
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
        pts.push_back({{x0 + (i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp}, {}});
}

TEST(ThinnestBody, ABoxIsItsSmallestSideInParticles) {
  std::vector<LatticePoint> pts;
  addBox(pts, 8, 2, 5, 0);  // a stake 2 particles across
  const ThinnestBody t = thinnestBody(pts, kDp);
  EXPECT_EQ(t.bodies, 1u);
  EXPECT_EQ(t.particles, 2);
  EXPECT_NEAR(t.extent, 2 * kDp, 1e-12);
  EXPECT_NEAR(std::abs(t.direction[1]), 1.0, 1e-9);
}

TEST(ThinnestBody, TheThinnestOfSeveralBodiesCounts) {
  std::vector<LatticePoint> pts;
  addBox(pts, 6, 6, 6, 0);
  addBox(pts, 3, 6, 6, 0.2);  // 0.2 m away: a second body, 3 across
  const ThinnestBody t = thinnestBody(pts, kDp);
  EXPECT_EQ(t.bodies, 2u);
  EXPECT_EQ(t.particles, 3);
  EXPECT_NEAR(t.at[0], 0.2 + 1.5 * kDp, 1e-12);  // the thin one's centre
}

TEST(ThinnestBody, ASlabTiltedOffTheLatticeIsMeasuredAcrossItsPlane) {
  // Lattice points within 0.025 m of the plane x = z (normal (1, 0, 1)/sqrt 2): a slab 0.05 m
  // thick, 5 spacings, tilted 45 deg. Along x or z it spans far more; across its plane the
  // centres' span plus one spacing is the thickness to within a spacing.
  std::vector<LatticePoint> pts;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 40; ++k) {
        const double x = (i + 0.5) * kDp, y = (j + 0.5) * kDp, z = (k + 0.5) * kDp;
        if (std::abs(x - z) / std::sqrt(2.0) <= 0.025) pts.push_back({{x, y, z}, {}});
      }
  const ThinnestBody t = thinnestBody(pts, kDp);
  EXPECT_EQ(t.bodies, 1u);
  EXPECT_GE(t.extent, 0.05 - 1e-9);
  EXPECT_LE(t.extent, 0.05 + kDp);
  EXPECT_NEAR(std::abs(t.direction[0]), std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(std::abs(t.direction[2]), std::sqrt(0.5), 1e-6);
  EXPECT_EQ(t.particles, static_cast<int>(std::floor(t.extent / kDp + 1e-6)));
}

// Two blocks whose facing particle columns are 3 spacings apart (centres): a free width of 2
// spacings, the distance less one spacing; one block alone has no gap to measure.
TEST(ThinnestBody, TheNarrowestGapBetweenBodiesIsTheirClosestParticlesLessASpacing) {
  std::vector<LatticePoint> pts;
  addBox(pts, 4, 4, 4, 0);
  addBox(pts, 4, 4, 4, 0.06);  // first column at 0.065, the other block's last at 0.035
  const ThinnestBody t = thinnestBody(pts, kDp);
  EXPECT_EQ(t.bodies, 2u);
  EXPECT_NEAR(t.narrowest_gap, 0.02, 1e-12);
  EXPECT_NEAR(t.gap_at[0], 0.05, 1e-12);
  std::vector<LatticePoint> one;
  addBox(one, 4, 4, 4, 0);
  EXPECT_LT(thinnestBody(one, kDp).narrowest_gap, 0);
  // Beyond 3 spacings apart (centres), no gap is reported: it is resolved whatever it is.
  std::vector<LatticePoint> far;
  addBox(far, 4, 4, 4, 0);
  addBox(far, 4, 4, 4, 0.07);  // 4 spacings between the facing columns' centres
  EXPECT_LT(thinnestBody(far, kDp).narrowest_gap, 0);
}

TEST(ThinnestBody, NoPointsNoBody) { EXPECT_EQ(thinnestBody({}, kDp).bodies, 0u); }

}  // namespace
}  // namespace scree::geometry
