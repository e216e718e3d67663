// SPDX-License-Identifier: Apache-2.0
// The mirror image of a particle across a symmetry plane (core/mirror_images.h): what the
// reflection x -> 2 p - x along the plane's axis does to each kind of field.
#include "scree/core/mirror_images.h"

#include <gtest/gtest.h>

namespace scree {
namespace {

TEST(MirrorImages, AReflectionAcrossYNegatesWhatHoldsYOnce) {
  ParticleSet set;
  addStandardFields(set);
  set.addField({std::string(field::kMirrorOf), FieldType::Int32, 1, "", true, true});
  set.resize(2);
  set.f64(field::kPosition, 0)[0] = 0.1, set.f64(field::kPosition, 1)[0] = 0.3;
  set.f64(field::kPosition, 2)[0] = 0.5;
  set.f64(field::kVelocity, 0)[0] = 1, set.f64(field::kVelocity, 1)[0] = 2;
  set.f64(field::kVelocity, 2)[0] = 3;
  for (int c = 0; c < 6; ++c) set.f64(field::kDeviatoricStress, c)[0] = 10.0 * (c + 1);
  set.f64(field::kDensity)[0] = 1500;
  set.i32(field::kId)[0] = 7, set.i32(field::kId)[1] = 8;
  set.i32(field::kMirrorOf)[0] = -1;
  set.i32(field::kMirrorOf)[1] = 3;  // already an image (of id 3)
  const std::vector<SymmetryPlane> planes{{0, -0.2, 1}, {1, 0.25, -1}};
  const std::uint32_t sources[] = {0, 1};
  appendMirrorImages(set, sources, planes, 1);
  ASSERT_EQ(set.size(), 4u);
  EXPECT_DOUBLE_EQ(set.f64(field::kPosition, 0)[2], 0.1);
  EXPECT_DOUBLE_EQ(set.f64(field::kPosition, 1)[2], 0.2);  // 2 * 0.25 - 0.3
  EXPECT_DOUBLE_EQ(set.f64(field::kPosition, 2)[2], 0.5);
  EXPECT_EQ(set.f64(field::kVelocity, 1)[2], -2.0);
  EXPECT_EQ(set.f64(field::kVelocity, 0)[2], 1.0);
  // xx yy zz xy yz zx: xy and yz hold y once.
  const double want[6] = {10, 20, 30, -40, -50, 60};
  for (int c = 0; c < 6; ++c) EXPECT_EQ(set.f64(field::kDeviatoricStress, c)[2], want[c]);
  EXPECT_EQ(set.f64(field::kDensity)[2], 1500.0);
  EXPECT_EQ(set.i32(field::kId)[2], 7 + (1 << 29));  // plane 1
  EXPECT_EQ(set.i32(field::kMirrorOf)[2], 7);        // a real particle's image
  EXPECT_EQ(set.i32(field::kMirrorOf)[3], 3);        // an image's image: the same real one
  EXPECT_EQ(mirrorSign(3, 0, 0), -1.0);
  EXPECT_EQ(mirrorSign(6, 5, 0), -1.0);  // zx holds x
  EXPECT_EQ(mirrorSign(6, 4, 0), 1.0);   // yz does not
  EXPECT_EQ(mirrorSign(1, 0, 2), 1.0);
}

}  // namespace
}  // namespace scree
