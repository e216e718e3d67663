// SPDX-License-Identifier: Apache-2.0
// The geostatic start (geometry/initial_stress.h) against the closed forms of a layer at rest:
// on a level top sigma_v = -rho0 |g| d and sigma_h = K0 sigma_v; on a layer parallel to a
// slope the infinite slope's equilibrium, sigma n = rho0 d g (e.g. Craig's Soil Mechanics,
// infinite slopes); the admissible K0 against Rankine's active and passive ratios.
#include "scree/geometry/initial_stress.h"

#include <cmath>

#include "geometry_test_util.h"
#include "scree/core/error.h"
#include "scree/core/run_parameters.h"
#include "scree/geometry/scene_builder.h"

#include <gmock/gmock.h>

namespace scree::geometry::test {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = 3.14159265358979323846;

// The full stress sigma = S - P I of particle i, P from the density rho0 (1 + P/K).
std::array<double, 6> stressOf(const BuiltScene& scene, const RunParameters& p, std::size_t i) {
  const ParticleSet& set = scene.particles;
  const double P = (set.f64(field::kDensity)[i] / p.material.density - 1) * p.bulk_modulus;
  std::array<double, 6> sigma{};
  for (int c = 0; c < 6; ++c)
    sigma[c] = set.f64(field::kDeviatoricStress, c)[i] - (c < 3 ? P : 0.0);
  return sigma;
}

class InitialStressTest : public ScratchTest {
 protected:
  // A 0.2 x 0.2 x 0.1 m box of sand (dp 0.02 m, rho0 2000 kg/m^3) on a floor under `gravity`,
  // with these extra keys on the fill; the stress applied.
  BuiltScene build(const std::string& gravity, const std::string& fill_keys,
                   RunParameters& params) {
    const std::string text =
        "name: t\nunits: SI\ndp: 0.02\nmaterial: {rho: 2000, E: 5e6, nu: 0.3, phi: 30}\n"
        "stiffness: {model: elastic}\ntime: {end: 0.01, output_interval: 0.01}\n"
        "gravity: " +
        gravity + "\nfills:\n  - {name: layer, shape: box, min: -0.1 -0.1 0 m, max: 0.1 0.1 0.1 m" +
        fill_keys +
        "}\nwalls:\n  - {name: floor, shape: floor, level: 0 m, center: 0 0 0 m, radius: "
        "0.3 m}\n";
    const auto file = CaseFile::fromString(text, path("case.yaml"));
    params = parseRunParameters(file.root());
    BuiltScene scene = buildScene(file.root(), params);
    file.requireAllUsed();
    resolveStiffness(params);
    applyInitialStress(scene, params);
    return scene;
  }
};

TEST_F(InitialStressTest, ALevelFillCarriesItsWeightWithK0AlongIt) {
  RunParameters p;
  const BuiltScene scene = build("0 0 -10 m/s^2", ", k0: 0.5", p);
  const auto z = scene.particles.f64(field::kPosition, 2);
  const auto kind = scene.particles.i32(field::kKind);
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    if (kind[i] != kSand) continue;
    const double depth = 0.1 - z[i];  // the top particle's upper face is at z = 0.1 m
    const auto s = stressOf(scene, p, i);
    EXPECT_NEAR(s[2], -2000 * 10 * depth, 1e-9 * 2000) << i;
    EXPECT_NEAR(s[0], 0.5 * s[2], 1e-9 * 2000) << i;
    EXPECT_NEAR(s[1], 0.5 * s[2], 1e-9 * 2000) << i;
    EXPECT_NEAR(s[3], 0, 1e-9) << i;
    EXPECT_NEAR(s[4], 0, 1e-9) << i;
    EXPECT_NEAR(s[5], 0, 1e-9) << i;
  }
}

// Gravity tilted 20 deg towards +x over a level floor: the layer is an infinite slope whose
// normal is z. The plane normal to z at depth d carries sigma_zz = rho0 g_z d and the shear
// sigma_zx = rho0 g_x d, the whole weight above it; the old start (principal axes along g)
// carried a shear of (1 - K0) sin cos only.
TEST_F(InitialStressTest, ALayerOnASlopeStartsInTheInfiniteSlopesEquilibrium) {
  RunParameters p;
  const double th = 20 * kPi / 180, gx = 10 * std::sin(th), gz = -10 * std::cos(th);
  const BuiltScene scene = build(std::to_string(gx) + " 0 " + std::to_string(gz) + " m/s^2",
                                 ", k0: 1, surface_normal: 0 0 1", p);
  const auto z = scene.particles.f64(field::kPosition, 2);
  const auto kind = scene.particles.i32(field::kKind);
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    if (kind[i] != kSand) continue;
    const double depth = 0.1 - z[i];
    const auto s = stressOf(scene, p, i);
    EXPECT_NEAR(s[2], 2000 * p.gravity[2] * depth, 1e-9 * 2000) << i;  // g as read (to_string)
    EXPECT_NEAR(s[5], 2000 * p.gravity[0] * depth, 1e-9 * 2000) << i;  // zx: the slope's shear
    EXPECT_NEAR(s[0], s[2], 1e-9 * 2000) << i;                         // K0 = 1 along the layer
    EXPECT_NEAR(s[1], s[2], 1e-9 * 2000) << i;
    EXPECT_NEAR(s[3], 0, 1e-9) << i;
    EXPECT_NEAR(s[4], 0, 1e-9) << i;
  }
}

// The floor's particles under the fill start with the pressure that carries it: the normal
// stress of the layer's field continued to their depth, rho0 |g_n| d (a dynamic boundary's
// pressure comes from its density, so left at rho0 it would not hold the fill up at first);
// the floor beyond the fill stays at rho0.
TEST_F(InitialStressTest, TheFloorUnderAFillStartsCarryingIt) {
  RunParameters p;
  const double th = 20 * kPi / 180;
  const BuiltScene scene = build(
      std::to_string(10 * std::sin(th)) + " 0 " + std::to_string(-10 * std::cos(th)) + " m/s^2",
      ", surface_normal: 0 0 1", p);
  const auto x = scene.particles.f64(field::kPosition, 0),
             y = scene.particles.f64(field::kPosition, 1),
             z = scene.particles.f64(field::kPosition, 2);
  const auto rho = scene.particles.f64(field::kDensity);
  const auto kind = scene.particles.i32(field::kKind);
  int under = 0, beyond = 0;
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    if (kind[i] != kWall) continue;
    const double P = (rho[i] / 2000 - 1) * p.bulk_modulus;
    if (std::abs(x[i]) < 0.1 && std::abs(y[i]) < 0.1) {
      EXPECT_NEAR(P, -2000 * p.gravity[2] * (0.1 - z[i]), 1e-6 * 2000) << i;
      ++under;
    } else if (std::abs(x[i]) > 0.16 || std::abs(y[i]) > 0.16) {
      EXPECT_EQ(rho[i], 2000) << i;
      ++beyond;
    }
  }
  EXPECT_GT(under, 100);
  EXPECT_GT(beyond, 100);
}

// Rankine (e.g. Craig's Soil Mechanics, lateral earth pressure): on a level top a
// cohesionless soil is at yield at K_a = (1 - sin phi)/(1 + sin phi) and K_p = 1/K_a.
TEST(AdmissibleK0, OnALevelTopIsRankinesActiveToPassive) {
  const double phi = 30 * kPi / 180;
  const auto range = admissibleK0(phi, 0);
  ASSERT_TRUE(range);
  EXPECT_NEAR(range->lo, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(range->hi, 3.0, 1e-12);
  EXPECT_NEAR(mobilisedFrictionAngle(1.0 / 3.0, 0), phi, 1e-12);
  EXPECT_NEAR(mobilisedFrictionAngle(1.0, 0), 0, 1e-12);
}

// On a 20 deg slope, phi 30 deg: the bounds are where the circle through sigma_zz = 1 and
// tau = tan 20 deg touches the envelope; at K0 = 1 the circle's radius is tan 20 deg,
// mobilising asin(tan 20 deg) = 21.34 deg; the elastic nu/(1 - nu) = 0.429 lies beyond.
TEST(AdmissibleK0, OnASlopeTheBoundsLieOnTheYieldSurface) {
  const double phi = 30 * kPi / 180, t = std::tan(20 * kPi / 180);
  const auto range = admissibleK0(phi, t);
  ASSERT_TRUE(range);
  EXPECT_NEAR(mobilisedFrictionAngle(range->lo, t), phi, 1e-12);
  EXPECT_NEAR(mobilisedFrictionAngle(range->hi, t), phi, 1e-12);
  EXPECT_NEAR(range->lo, 0.63166, 1e-5);
  EXPECT_NEAR(range->hi, 2.70168, 1e-5);
  EXPECT_NEAR(mobilisedFrictionAngle(1, t) * 180 / kPi, 21.34, 0.01);
  EXPECT_GT(mobilisedFrictionAngle(0.3 / 0.7, t), phi);
  EXPECT_FALSE(admissibleK0(phi, std::tan(31 * kPi / 180)));
}

TEST_F(InitialStressTest, TheReportWarnsOfAStartBeyondTheYieldSurface) {
  RunParameters p;
  const double th = 20 * kPi / 180;
  const std::string g =
      std::to_string(10 * std::sin(th)) + " 0 " + std::to_string(-10 * std::cos(th)) + " m/s^2";
  const auto lines = describeInitialStress(build(g, ", surface_normal: 0 0 1", p), p);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_THAT(lines[0], HasSubstr("beyond the Mohr-Coulomb surface"));
  EXPECT_THAT(lines[0], HasSubstr("0.632 to 2.7"));
  const auto inside = describeInitialStress(build(g, ", k0: 1, surface_normal: 0 0 1", p), p);
  EXPECT_THAT(inside[0], ::testing::Not(HasSubstr("warning")));
}

TEST_F(InitialStressTest, ASurfaceNormalAlongGravityIsAnErrorNamingTheKey) {
  RunParameters p;
  try {
    build("0 0 -10 m/s^2", ", surface_normal: 0 0 -1", p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("surface_normal"));
    EXPECT_THAT(e.what(), HasSubstr("against gravity"));
  }
}

}  // namespace
}  // namespace scree::geometry::test
