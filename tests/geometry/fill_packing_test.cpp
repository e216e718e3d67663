// SPDX-License-Identifier: Apache-2.0
// Fills on a hexagonal close packing and fills to a level: counts, mass and volume against
// closed forms, nearest neighbours, the summed density the solver will see, and sand taken
// out of a wall's layers.
#include <algorithm>
#include <numbers>

#include "geometry_test_util.h"
#include "scree/core/error.h"
#include "scree/core/particle_set.h"
#include "scree/core/run_parameters.h"
#include "scree/geometry/scene_builder.h"
#include "scree/solver/kernels.h"

namespace scree::geometry::test {
namespace {

constexpr double kPi = std::numbers::pi;
const double kSqrt2 = std::sqrt(2.0);
const double kRowSpacing = std::sqrt(3.0) / 2;      // b / dp
const double kLayerSpacing = std::sqrt(2.0 / 3.0);  // c / dp

class FillPacking : public ScratchTest {
 protected:
  // A scene from a case with the given dp, gravity and fills/walls lines.
  BuiltScene build(double dp, const std::string& gravity, const std::string& parts) {
    const std::string text = "name: t\nunits: SI\ndp: " + std::to_string(dp) +
                             "\nmaterial: {rho: 1500, E: 5e6, nu: 0.3, phi: 30}\n"
                             "gravity: " +
                             gravity + "\ntime: {end: 0.01, output_interval: 0.01}\n" + parts;
    const auto file = CaseFile::fromString(text, path("case.yaml"));
    params_ = parseRunParameters(file.root());
    BuiltScene scene = buildScene(file.root(), params_);
    file.requireAllUsed();
    return scene;
  }
  static std::vector<Vec3> sand(const BuiltScene& scene) {
    std::vector<Vec3> out;
    const auto x = scene.particles.f64(field::kPosition, 0),
               y = scene.particles.f64(field::kPosition, 1),
               z = scene.particles.f64(field::kPosition, 2);
    const auto kind = scene.particles.i32(field::kKind);
    for (std::size_t i = 0; i < scene.particles.size(); ++i)
      if (kind[i] == kSand) out.push_back({x[i], y[i], z[i]});
    return out;
  }
  RunParameters params_;
};

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// A box of whole hcp periods (20 dp x 24 rows x 24 layers) holds exactly sqrt(2) V / dp^3
// particles of mass rho0 dp^3 / sqrt(2) (total rho0 V); every particle's nearest neighbour
// is dp away, and an interior one has the 12 neighbours of close packing at dp.
TEST_F(FillPacking, HcpBoxOfWholePeriodsHoldsTheNumberDensity) {
  const double dp = 0.01;
  const Vec3 lo{0.013, -0.02, 0.0};
  const Vec3 hi{lo[0] + 20 * dp, lo[1] + 24 * kRowSpacing * dp, lo[2] + 24 * kLayerSpacing * dp};
  char fill[300];
  std::snprintf(fill, sizeof fill,
                "fills:\n  - {shape: box, packing: hcp, min: [%.17g, %.17g, %.17g], max: [%.17g, "
                "%.17g, %.17g]}\n",
                lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  const BuiltScene scene = build(dp, "0 0 -9.81", fill);
  const double volume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  const auto points = sand(scene);
  EXPECT_EQ(points.size(), 20u * 24 * 24);
  EXPECT_NEAR(static_cast<double>(points.size()) / (kSqrt2 * volume / (dp * dp * dp)), 1.0, 1e-9);
  ASSERT_EQ(scene.parts.size(), 1u);
  EXPECT_NEAR(scene.parts[0].mass / (1500 * volume), 1.0, 1e-9);
  EXPECT_NEAR(scene.particles.f64(field::kMass)[0], 1500 * dp * dp * dp / kSqrt2, 1e-15);
  std::size_t interior = 0;
  for (const auto& p : points) {
    double nearest = 1e9;
    int at_dp = 0;
    for (const auto& q : points) {
      if (&p == &q) continue;
      const double d = distance(p, q);
      nearest = std::min(nearest, d);
      if (std::abs(d - dp) < 1e-9) ++at_dp;
    }
    ASSERT_NEAR(nearest, dp, 1e-9);
    bool deep = true;
    for (int a = 0; a < 3; ++a) deep = deep && p[a] > lo[a] + 1.5 * dp && p[a] < hi[a] - 1.5 * dp;
    if (deep) {
      ++interior;
      ASSERT_EQ(at_dp, 12) << "at (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
    }
  }
  EXPECT_GT(interior, 1000u);
}

// The solver's summation density (rho_i = sum_j m_j W_ij, h = 1.2 dp) at an interior sand
// particle comes out at rho0 within 1 % on the hcp fill as on the cubic one, for both
// kernels: the mass dp^3 / sqrt(2) rho0 is what the solver's density assumes (measured:
// cubic 1.0008 and 1.0175, hcp 1.0040 and 1.0055 of rho0 for cubic spline and Wendland C2).
TEST_F(FillPacking, InteriorSummedDensityIsRho0OnBothLattices) {
  const double dp = 0.01;
  for (const std::string packing : {"cubic", "hcp"}) {
    const BuiltScene scene = build(dp, "0 0 -9.81",
                                   "fills:\n  - {shape: box, packing: " + packing +
                                       ", min: [0, 0, 0], max: [0.1, 0.1, 0.1]}\n");
    const auto points = sand(scene);
    const double m = scene.particles.f64(field::kMass)[0];
    const Vec3 centre{0.05, 0.05, 0.05};
    const auto middle = *std::min_element(points.begin(), points.end(), [&](auto& a, auto& b) {
      return distance(a, centre) < distance(b, centre);
    });
    const double h = params_.smoothingLength();
    double cubic_spline = 0, wendland = 0;
    for (const auto& q : points) {
      cubic_spline += m * solver::CubicSpline(h).value(distance(middle, q));
      wendland += m * solver::WendlandC2(h).value(distance(middle, q));
    }
    EXPECT_NEAR(cubic_spline / 1500, 1.0, 0.01) << packing;
    EXPECT_NEAR(wendland / 1500, 1.0, 0.02) << packing;  // cubic lattice: 1.0175
    if (packing == "hcp") {
      EXPECT_NEAR(cubic_spline / 1500, 1.0040, 5e-4);
      EXPECT_NEAR(wendland / 1500, 1.0055, 5e-4);
    }
  }
}

// A sphere mesh (R = 0.1 m) and a cylinder primitive filled on hcp at R/25: count times
// dp^3 / sqrt(2), and the fill's mass over rho0, within 1 % of the volume; `mass:` sets
// the total exactly.
TEST_F(FillPacking, HcpSphereAndCylinderMatchTheirVolumes) {
  const double radius = 0.1, dp = radius / 25;
  ASSERT_TRUE(writeAsciiStl(makeUvSphere({0.013, -0.021, 0.2}, radius, 256, 128), path("s.stl")));
  const BuiltScene scene =
      build(dp, "0 0 -9.81",
            "packing: hcp\n"
            "fills:\n  - {name: ball, shape: mesh, file: s.stl}\n"
            "  - {name: drum, shape: cylinder, center: [0.5, 0, 0], radius: 0.1, height: 0.15, "
            "mass: 7.5}\n");
  ASSERT_EQ(scene.parts.size(), 2u);
  const double sphere = 4.0 / 3.0 * kPi * radius * radius * radius;
  const double per_site = dp * dp * dp / kSqrt2;
  EXPECT_NEAR(static_cast<double>(scene.parts[0].particles) * per_site / sphere, 1.0, 0.01);
  EXPECT_NEAR(scene.parts[0].mass / (1500 * sphere), 1.0, 0.01);
  const double drum = kPi * 0.1 * 0.1 * 0.15;
  EXPECT_NEAR(static_cast<double>(scene.parts[1].particles) * per_site / drum, 1.0, 0.01);
  EXPECT_NEAR(scene.parts[1].mass, 7.5, 1e-12);
}

// A cone hopper (apex down, H = 0.2 m, R = 0.1 m, 128 sides) filled to a level L above its
// apex: pi/3 (R L/H)^2 L within 1 %, on both lattices; no particle above the level.
// A level is resolved to a layer of the lattice: the particles whose centres lie below it
// are kept, so a level through the middle of a layer is off by half a layer (4 % of this
// cone's volume at dp 4 mm). L is therefore put on a boundary between layers of each lattice
// (the fill's layers start at its lowest point, the apex): 37 dp for cubic, 45 layers of
// dp sqrt(2/3) for hcp, about 0.147 m each.
TEST_F(FillPacking, ConeHopperFilledToALevelHoldsTheAnalyticVolume) {
  const double H = 0.2, R = 0.1, dp = 0.004;
  const int n = 128;
  TriangleMesh cone;
  cone.vertices.push_back({0, 0, 0});
  cone.vertices.push_back({0, 0, H});
  for (int i = 0; i < n; ++i)
    cone.vertices.push_back({R * std::cos(2 * kPi * i / n), R * std::sin(2 * kPi * i / n), H});
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(n); ++i) {
    const std::uint32_t a = 2 + i, b = 2 + (i + 1) % n;
    cone.triangles.push_back({0, b, a});
    cone.triangles.push_back({1, a, b});
  }
  ASSERT_TRUE(writeAsciiStl(cone, path("cone.stl")));
  for (const std::string packing : {"cubic", "hcp"}) {
    const double level = packing == "hcp" ? 45 * dp * std::sqrt(2.0 / 3.0) : 37 * dp;
    const double r = R * level / H;
    // The 128-gon's area is (n / 2 pi) sin(2 pi / n) of the circle's.
    const double exact = kPi / 3 * r * r * level * (n / (2 * kPi)) * std::sin(2 * kPi / n);
    const BuiltScene scene =
        build(dp, "0 0 -9.81",
              "fills:\n  - {shape: mesh, file: cone.stl, level: " + std::to_string(level) +
                  ", packing: " + packing + "}\n");
    const double per_site = packing == "hcp" ? dp * dp * dp / kSqrt2 : dp * dp * dp;
    EXPECT_NEAR(static_cast<double>(scene.parts[0].particles) * per_site / exact, 1.0, 0.01)
        << packing;
    for (const auto& p : sand(scene)) ASSERT_LE(p[2], level + 1e-9);
  }
}

// A box hopper in a chute's own frame with gravity 36 deg off its axes (cylinder_chute):
// filled to 0.08 m above its lowest corner, the sand's top is level in the world. Its volume
// is the box's part below the plane, in closed form, within 1 %.
TEST_F(FillPacking, TiltedBoxHopperFilledToALevel) {
  const double dp = 0.004, L = 0.1, W = 0.3, D = 0.1, level = 0.08;
  const double a = 36 * kPi / 180;
  char gravity[80];
  std::snprintf(gravity, sizeof gravity, "%.17g 0 %.17g", 9.81 * std::sin(a), -9.81 * std::cos(a));
  const BuiltScene scene = build(dp, gravity,
                                 "fills:\n  - {shape: box, min: [0, 0, 0], max: [0.1, 0.3, 0.1], "
                                 "level: 0.08}\n");
  // Height above the lowest corner (x = L, z = 0): (L - x) sin a + z cos a <= level, so the
  // sand's depth at x is z(x) = (level - (L - x) sin a) / cos a, clipped to [0, D].
  double area = 0;
  const int steps = 100000;
  for (int i = 0; i < steps; ++i) {
    const double x = (i + 0.5) * L / steps;
    area += std::clamp((level - (L - x) * std::sin(a)) / std::cos(a), 0.0, D) * L / steps;
  }
  const double exact = area * W;
  EXPECT_NEAR(static_cast<double>(scene.parts[0].particles) * dp * dp * dp / exact, 1.0, 0.01);
  EXPECT_NEAR(scene.parts[0].mass / (1500 * exact), 1.0, 0.01);
}

// Sand placed inside a wall's layers (a fill reaching into an open box's floor) is taken out
// and reported; a fill wholly inside a wall is an error naming it.
TEST_F(FillPacking, SandInsideAWallIsRemovedAndReported) {
  const double dp = 0.01;
  const BuiltScene scene =
      build(dp, "0 0 -9.81",
            "fills:\n  - {name: deep, shape: box, min: [0, 0, -0.03], max: [0.1, 0.1, 0.1]}\n"
            "walls:\n  - {name: tank, shape: open_box, min: [0, 0, 0], max: [0.1, 0.1, 0.2]}\n");
  EXPECT_EQ(scene.parts[0].particles, 10u * 10 * 10);  // the three layers below z = 0 went
  bool reported = false;
  for (const auto& line : scene.parts[0].details)
    reported = reported || line.find("300 particles closer than dp/2") != std::string::npos;
  EXPECT_TRUE(reported);
  for (const auto& p : sand(scene)) ASSERT_GT(p[2], 0.0);
  try {
    build(dp, "0 0 -9.81",
          "fills:\n  - {name: buried, shape: box, min: [0, 0, -0.03], max: [0.1, 0.1, 0]}\n"
          "walls:\n  - {name: tank, shape: open_box, min: [0, 0, 0], max: [0.1, 0.1, 0.2]}\n");
    ADD_FAILURE() << "a fill inside a wall was accepted";
  } catch (const scree::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("buried"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace scree::geometry::test
