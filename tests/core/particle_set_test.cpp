// SPDX-License-Identifier: Apache-2.0
// ParticleSet::keep, by which the solver removes sand that left the domain (guards.action:
// warn): every field and component keeps the listed particles in the listed order.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "scree/core/error.h"
#include "scree/core/particle_set.h"

namespace scree {
namespace {

TEST(ParticleSet, KeepDropsTheUnlistedParticlesFromEveryField) {
  ParticleSet s;
  addStandardFields(s);
  s.resize(5);
  for (std::size_t i = 0; i < 5; ++i) {
    for (int c = 0; c < 3; ++c) s.f64(field::kPosition, c)[i] = 10.0 * c + static_cast<double>(i);
    s.i32(field::kId)[i] = static_cast<std::int32_t>(i);
  }
  const std::vector<std::uint32_t> kept{4, 0, 2};
  s.keep(kept);
  ASSERT_EQ(s.size(), 3u);
  for (const auto& f : s.fields())
    for (int c = 0; c < f.components; ++c) {
      const std::size_t size =
          f.type == FieldType::Float64 ? s.f64(f.name, c).size() : s.i32(f.name, c).size();
      EXPECT_EQ(size, 3u) << f.name << " component " << c;
    }
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(s.i32(field::kId)[i], static_cast<std::int32_t>(kept[i]));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(s.f64(field::kPosition, c)[i], 10.0 * c + kept[i]);
  }
  const std::vector<std::uint32_t> bad{0, 7};
  EXPECT_THROW(s.keep(bad), Error);
}

}  // namespace
}  // namespace scree
