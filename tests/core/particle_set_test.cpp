// SPDX-License-Identifier: Apache-2.0
// ParticleSet::keep, by which the solver removes sand that left the domain (guards.action:
// warn): every field and component keeps the listed particles in the listed order; and
// ParticleSet::permute, the solver's sort, which reorders the span that moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "scree/core/error.h"
#include "scree/core/particle_set.h"

namespace scree {
namespace {

// n particles whose fields tell them apart: id i, position (i, 10 + i, 20 + i), velocity
// (i, 0.5 + i, 1 + i), density 1000 + i.
ParticleSet numberedSet(std::size_t n) {
  ParticleSet s;
  addStandardFields(s);
  s.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto d = static_cast<double>(i);
    for (int c = 0; c < 3; ++c) {
      s.f64(field::kPosition, c)[i] = 10.0 * c + d;
      s.f64(field::kVelocity, c)[i] = 0.5 * c + d;
    }
    s.f64(field::kDensity)[i] = 1000.0 + d;
    s.i32(field::kId)[i] = static_cast<std::int32_t>(i);
  }
  return s;
}

// The order that moves nothing: 0, 1, ..., n - 1.
std::vector<std::uint32_t> unchangedOrder(std::size_t n) {
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  return order;
}

TEST(ParticleSet, KeepDropsTheUnlistedParticlesFromEveryField) {
  ParticleSet s = numberedSet(5);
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

// The permutation against the plain gather new[i] = old[order[i]], on a permutation with
// fixed points, short and long cycles; then orders that are not permutations are refused.
TEST(ParticleSet, PermuteMovesEveryFieldAsAGatherWould) {
  const std::size_t n = 1000;
  ParticleSet s = numberedSet(n);
  std::vector<std::uint32_t> order = unchangedOrder(n);
  std::mt19937 g(3);
  std::shuffle(order.begin() + 500, order.end(), g);  // one part shuffled: long cycles
  for (std::size_t i = 0; i + 1 < 200; i += 4) std::swap(order[i], order[i + 1]);  // 2-cycles
  s.permute(order);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(s.i32(field::kId)[i], static_cast<std::int32_t>(order[i]));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(s.f64(field::kVelocity, c)[i], 0.5 * c + order[i]);
  }
  std::vector<std::uint32_t> twice(order);
  twice[1] = twice[0];
  EXPECT_THROW(s.permute(twice), Error);
  std::vector<std::uint32_t> outside(order);
  outside[0] = static_cast<std::uint32_t>(n);
  EXPECT_THROW(s.permute(outside), Error);
  EXPECT_THROW(s.permute(std::vector<std::uint32_t>(n - 1, 0)), Error);
  for (std::size_t i = 0; i < n; ++i)  // a refused order leaves the set as it was
    EXPECT_EQ(s.i32(field::kId)[i], static_cast<std::int32_t>(order[i]));
}

// The solver's sorts move only the sand, behind an unchanged block of walls: a permutation
// that is the identity on a prefix and a suffix, applied to the part between, and a
// non-permutation that hides its fault next to the unchanged parts still refused.
TEST(ParticleSet, PermuteWithUnchangedEndsMovesOnlyTheMiddle) {
  const std::size_t n = 600;
  ParticleSet s = numberedSet(n);
  std::vector<std::uint32_t> order = unchangedOrder(n);
  std::mt19937 g(11);
  std::shuffle(order.begin() + 400, order.begin() + 550, g);
  s.permute(order);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(s.i32(field::kId)[i], static_cast<std::int32_t>(order[i]));
    EXPECT_EQ(s.f64(field::kDensity)[i], 1000.0 + order[i]);
  }
  std::vector<std::uint32_t> reaches_out = unchangedOrder(n);
  reaches_out[450] = 10;  // particle 10 twice: once in place, once moved
  EXPECT_THROW(s.permute(reaches_out), Error);
  s.permute(unchangedOrder(n));
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_EQ(s.i32(field::kId)[i], static_cast<std::int32_t>(order[i]));
}

// An ascending keep (the solver dropping its mirror images, or sand that left) is applied in
// place; it must give what the gather gives.
TEST(ParticleSet, AnAscendingKeepGivesTheGather) {
  const std::size_t n = 300;
  ParticleSet s = numberedSet(n);
  std::vector<std::uint32_t> kept;
  for (std::uint32_t i = 0; i < n; ++i)
    if (i < 200 || i % 3 != 0) kept.push_back(i);  // the first 200 stay where they are
  s.keep(kept);
  ASSERT_EQ(s.size(), kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(s.i32(field::kId)[i], static_cast<std::int32_t>(kept[i]));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(s.f64(field::kPosition, c)[i], 10.0 * c + kept[i]);
    EXPECT_EQ(s.f64(field::kPosition, 2).size(), kept.size());
  }
}

// keepFirstAnd, by which the solver drops its mirror images without listing its walls: the
// same particles as keep() of the prefix and the list, and lists that are not ascending or
// reach into the prefix refused.
TEST(ParticleSet, KeepingAPrefixAndAListGivesTheKeepOfBoth) {
  const std::size_t n = 300, first = 120;
  ParticleSet s = numberedSet(n);
  std::vector<std::uint32_t> after;
  for (auto i = static_cast<std::uint32_t>(first); i < n; ++i)
    if (i % 4 != 1) after.push_back(i);
  s.keepFirstAnd(first, after);
  ASSERT_EQ(s.size(), first + after.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::uint32_t was = i < first ? static_cast<std::uint32_t>(i) : after[i - first];
    EXPECT_EQ(s.i32(field::kId)[i], static_cast<std::int32_t>(was));
    EXPECT_EQ(s.f64(field::kVelocity, 1)[i], 0.5 + was);
  }
  EXPECT_EQ(s.f64(field::kDensity).size(), s.size());
  const std::vector<std::uint32_t> into_prefix{119, 130}, descending{150, 140};
  EXPECT_THROW(s.keepFirstAnd(first, into_prefix), Error);
  EXPECT_THROW(s.keepFirstAnd(first, descending), Error);
  EXPECT_THROW(s.keepFirstAnd(s.size() + 1, {}), Error);
}

}  // namespace
}  // namespace scree
