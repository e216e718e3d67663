// SPDX-License-Identifier: Apache-2.0
// The physics checks (post/physics_checks.h) on made-up sand whose energy and pair distances
// are known in closed form.
#include "scree/post/physics_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace scree::post {
namespace {

constexpr std::array<double, 3> kGravity{0, 0, -9.81};

SandPoints lattice(int n, double dp) {  // n^3 particles dp apart, 1 kg each, at rest
  SandPoints s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        s.x.push_back((i + 0.5) * dp);
        s.y.push_back((j + 0.5) * dp);
        s.z.push_back((k + 0.5) * dp);
        s.mass.push_back(1.0);
        s.speed.push_back(0.0);
      }
  return s;
}

// Two particles: 2 kg at 3 m/s and 10 m up, 1 kg at rest and 1 m up: kinetic 9 J, potential
// 9.81 (2 x 10 + 1 x 1) = 206.01 J; the extent along g 9 m.
TEST(PhysicsChecks, EnergyIsKineticPlusGravitational) {
  SandPoints s;
  s.x = {0, 1};
  s.y = {0, 0};
  s.z = {10, 1};
  s.mass = {2, 1};
  s.speed = {3, 0};
  const SandEnergy e = sandEnergy(s, kGravity);
  EXPECT_DOUBLE_EQ(e.kinetic, 9.0);
  EXPECT_NEAR(e.potential, 206.01, 1e-12);
  EXPECT_DOUBLE_EQ(extentAlong(s, kGravity), 9.0);
}

// A lattice at dp has no pair closer than dp/2; moving one particle to 0.4 dp of its
// neighbour makes exactly one.
TEST(PhysicsChecks, ALatticeHasNoClosePairsUntilTwoParticlesMeet) {
  const double dp = 0.01;
  SandPoints s = lattice(6, dp);
  EXPECT_EQ(closePairs(s, 0.5 * dp), 0);
  EXPECT_EQ(closePairs(s, 1.01 * dp), 3 * 6 * 6 * 5);  // the lattice's nearest-neighbour bonds
  s.z[1] = s.z[0] + 0.4 * dp;                          // particle 1 sat dp above particle 0
  EXPECT_EQ(closePairs(s, 0.5 * dp), 1);
}

// Against counting every pair, on a random cloud with negative coordinates (cells below 0).
TEST(PhysicsChecks, ClosePairsAreEveryPairCloserThanTheDistance) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  SandPoints s;
  for (int i = 0; i < 600; ++i) {
    s.x.push_back(u(rng));
    s.y.push_back(u(rng));
    s.z.push_back(u(rng));
    s.mass.push_back(1);
    s.speed.push_back(0);
  }
  for (const double d : {0.002, 0.005, 0.013}) {
    std::int64_t brute = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      for (std::size_t j = i + 1; j < s.size(); ++j)
        brute += std::hypot(s.x[i] - s.x[j], s.y[i] - s.y[j], s.z[i] - s.z[j]) < d;
    EXPECT_EQ(closePairs(s, d), brute) << "distance " << d;
    EXPECT_GT(brute, 0);
  }
}

// Free fall conserves E: frames of a block falling as the closed form says gain nothing (to
// rounding). Frames 10 % faster than the fall gain 0.21 of the kinetic energy the fall gave,
// m g (g t^2 / 2), so 0.21 g t^2 / (2 H) of m g H.
TEST(PhysicsChecks, FreeFallGainsNothingAndAFasterFallIsEnergyGained) {
  const double dp = 0.01, g = 9.81, height = 4 * dp;  // the 5^3 lattice's extent: 4 dp
  for (const double factor : {1.0, 1.1}) {
    PhysicsChecks checks(kGravity, dp);
    double expected = 0;
    for (int f = 0; f <= 10; ++f) {
      const double t = 0.01 * f;
      SandPoints s = lattice(5, dp);
      for (std::size_t i = 0; i < s.size(); ++i) {
        s.z[i] -= 0.5 * g * t * t;
        s.speed[i] = factor * g * t;
      }
      const auto news = checks.addFrame(t, s);
      expected = (factor * factor - 1) * g * t * t / (2 * height);
      EXPECT_NEAR(checks.lastEnergyGain(), expected, 1e-12);
      EXPECT_FALSE(news.clumped);
    }
    EXPECT_NEAR(checks.result().energy_gain, expected, 1e-12);
    EXPECT_EQ(checks.result().energyGained(), factor > 1);  // 0.21 x 9.81 x 0.01 / 0.08 = 0.26
    if (factor > 1) {
      EXPECT_DOUBLE_EQ(checks.result().energy_gain_time, 0.1);
    }
    EXPECT_EQ(checks.result().close_pairs, 0);
  }
}

// Sand that leaves the run keeps the energy it had in its last frame. Grain 2 starts at
// z = -0.5 m, comes to rest at -1 m (friction took m g 0.5 m) and leaves through an open
// boundary: counted by id, E stays below the start; without ids its departure removes its
// (negative) energy and the rest reads as a gain of m g 0.5 m = 4.905 J, 0.4167 of
// m |g| H (2 kg, H = 0.6 m, the first frame's extent).
TEST(PhysicsChecks, SandThatLeavesKeepsItsEnergy) {
  const auto frame = [](std::vector<double> z, bool ids) {
    SandPoints s;
    s.z = std::move(z);
    s.x.assign(s.z.size(), 0.0);
    s.y.assign(s.z.size(), 0.0);
    s.mass.assign(s.z.size(), 1.0);
    s.speed.assign(s.z.size(), 0.0);
    if (ids)
      for (std::size_t i = 0; i < s.z.size(); ++i) s.id.push_back(static_cast<std::int32_t>(i + 1));
    return s;
  };
  for (const bool ids : {true, false}) {
    PhysicsChecks checks(kGravity, 0.01);
    checks.addFrame(0.0, frame({0.1, -0.5}, ids));
    checks.addFrame(0.1, frame({0.1, -1.0}, ids));
    checks.addFrame(0.2, frame({0.1}, ids));
    EXPECT_NEAR(checks.result().energy_gain, ids ? 0.0 : 4.905 / (2 * 9.81 * 0.6), 1e-12)
        << (ids ? "with ids" : "without ids");
  }
}

// The news says only the first frame where a check fails.
TEST(PhysicsChecks, EachCheckIsNewsOnlyOnce) {
  const double dp = 0.01;
  PhysicsChecks checks(kGravity, dp);
  SandPoints s = lattice(3, dp);
  EXPECT_FALSE(checks.addFrame(0, s).clumped);
  s.x[1] = s.x[0] + 0.1 * dp;
  s.z[1] = s.z[0];
  EXPECT_TRUE(checks.addFrame(0.1, s).clumped);
  EXPECT_FALSE(checks.addFrame(0.2, s).clumped);
  EXPECT_EQ(checks.result().close_pairs, 1);
  EXPECT_DOUBLE_EQ(checks.result().close_pairs_time, 0.1);
}

}  // namespace
}  // namespace scree::post
