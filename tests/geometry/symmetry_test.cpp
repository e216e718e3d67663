// SPDX-License-Identifier: Apache-2.0
// Symmetry planes in sphprep (geometry/symmetry.h): the sand behind a plane is left out, the
// walls behind it kept within their layers' depth, a fill given its total mass keeps its
// share of it, and a plane that would not mirror the lattice, or is not a half-space, is an
// error naming the key.
#include "scree/geometry/symmetry.h"
#include "geometry_test_util.h"
#include "scree/core/error.h"
#include "scree/core/log.h"
#include "scree/core/mirror_images.h"
#include "scree/core/run_parameters.h"
#include "scree/geometry/scene_builder.h"

#include <gmock/gmock.h>

namespace scree::geometry::test {
namespace {

using ::testing::HasSubstr;

class SymmetryTest : public ScratchTest {
 protected:
  // The scene of a 0.2 m box of sand centred on the axis (0, 0) on a floor, at dp 0.02 m,
  // with these lines (a symmetry: section); the InputError's message, or "".
  std::string build(const std::string& lines, BuiltScene* out = nullptr,
                    RunParameters* params_out = nullptr, const std::string& mass = "") {
    const std::string text =
        "name: t\nunits: SI\ndp: 0.02\nmaterial: {rho: 1500, E: 5e6, nu: 0.3, phi: 30}\n"
        "time: {end: 0.01, output_interval: 0.01}\n"
        "fills:\n  - {shape: box, min: -0.1 -0.1 0 m, max: 0.1 0.1 0.1 m" +
        mass +
        "}\n"
        "walls:\n  - {shape: floor, level: 0 m, center: 0 0 0 m, radius: 0.3 m}\n" +
        lines;
    try {
      const auto file = CaseFile::fromString(text, path("case.yaml"));
      RunParameters params = parseRunParameters(file.root());
      BuiltScene scene = buildScene(file.root(), params);
      file.requireAllUsed();
      if (out) *out = std::move(scene);
      if (params_out) *params_out = params;
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  static std::size_t count(const BuiltScene& s, ParticleKind kind) {
    std::size_t n = 0;
    for (const auto k : s.particles.i32(field::kKind)) n += k == kind;
    return n;
  }
};

// 10 x 10 x 5 sites of sand; keep +x and +y: a quarter, 5 x 5 x 5, with x, y > 0; the floor
// behind the planes only within kSymmetryWallDepthSupports supports (2.4 dp each at h/dp 1.2:
// what the solver's images, a list radius deep, sum over).
TEST_F(SymmetryTest, AQuarterKeepsAQuarterOfTheSandAndTheWallsTheSandCanSee) {
  BuiltScene whole, quarter;
  RunParameters params;
  ASSERT_EQ(build("", &whole), "");
  ASSERT_EQ(build("symmetry:\n  - {keep: +x}\n  - {keep: +y, at: 0 m}\n", &quarter, &params), "");
  EXPECT_EQ(count(whole, kSand), 500u);
  EXPECT_EQ(count(quarter, kSand), 125u);
  ASSERT_EQ(params.symmetry_planes.size(), 2u);
  EXPECT_EQ(params.symmetry_planes[0].axis, 0);
  EXPECT_EQ(params.symmetry_planes[1].axis, 1);
  EXPECT_EQ(params.symmetry_planes[1].side, 1);
  const auto x = quarter.particles.f64(field::kPosition, 0),
             y = quarter.particles.f64(field::kPosition, 1);
  const auto kind = quarter.particles.i32(field::kKind);
  double lowest_wall = 0;
  for (std::size_t i = 0; i < quarter.particles.size(); ++i) {
    if (kind[i] == kSand) {
      EXPECT_GT(x[i], 0.0);
      EXPECT_GT(y[i], 0.0);
    } else {
      lowest_wall = std::min({lowest_wall, x[i], y[i]});
    }
  }
  const double depth = kSymmetryWallDepthSupports * 2.4 * 0.02;
  EXPECT_GE(lowest_wall, -depth - 1e-12);
  EXPECT_LT(lowest_wall, -depth + 0.02);  // the floor does go on behind the planes, that far
}

// mass: 15 kg over the whole box: the half on one side gets 7.5 kg, 250 particles of 0.03 kg.
TEST_F(SymmetryTest, AFillGivenItsMassKeepsItsShare) {
  BuiltScene half;
  ASSERT_EQ(build("symmetry:\n  - {keep: -x}\n", &half, nullptr, ", mass: 15 kg"), "");
  ASSERT_EQ(count(half, kSand), 250u);
  const auto kind = half.particles.i32(field::kKind);
  const auto mass = half.particles.f64(field::kMass);
  double sand = 0;
  for (std::size_t i = 0; i < half.particles.size(); ++i)
    if (kind[i] == kSand) sand += mass[i];
  EXPECT_NEAR(sand, 7.5, 1e-12);
}

// A scene that is not its own mirror image runs, with a warning that says the run is of its
// mirrored twin. In an open box from -0.2 to 0.2 m (symmetric, on the lattice), a box of sand
// from x = -0.1 to 0.1 m has none; one to 0.14 m has 2 of its 12 layers (100 particles) with
// no image across x = 0. (A floor is not symmetric about its centre: its staggered layers are
// shifted by +dp/2, so one row of its rim has no image.)
TEST_F(SymmetryTest, AnAsymmetricSceneIsAWarningThatCountsWhatHasNoImage) {
  const auto count = [](const std::string& text) {
    std::size_t n = 0;
    for (const auto& w : log::warningsIssued()) n += w.find(text) != std::string::npos;
    return n;
  };
  const auto build_box = [&](const std::string& max_x) {
    const std::string text =
        "name: t\nunits: SI\ndp: 0.02\nmaterial: {rho: 1500, E: 5e6, nu: 0.3, phi: 30}\n"
        "time: {end: 0.01, output_interval: 0.01}\n"
        "fills:\n  - {shape: box, min: -0.1 -0.1 0 m, max: " +
        max_x +
        " 0.1 0.1 m}\n"
        "walls:\n  - {shape: open_box, min: -0.2 -0.2 0 m, max: 0.2 0.2 0.2 m}\n"
        "symmetry:\n  - {keep: +x}\n";
    const auto file = CaseFile::fromString(text, path("box.yaml"));
    RunParameters params = parseRunParameters(file.root());
    buildScene(file.root(), params);
  };
  const std::size_t before = count("no mirror image");
  build_box("0.1");
  EXPECT_EQ(count("no mirror image"), before);
  build_box("0.14");
  EXPECT_EQ(count("the sand: 100 of 600 particles have no mirror image across the symmetry "
                  "plane x = 0 m"),
            1u);
  EXPECT_EQ(count("no mirror image"), before + 1);  // the walls: none
}

// Plane strain: a slab between keep +y at -0.04 m and keep -y at 0.04 m keeps the sand between
// (10 x 4 x 5 sites), warns of nothing (the box and an open box's bottom and end walls mirror
// themselves across both faces where the run keeps them; a floor disc's rim would not) and
// reports the whole box's thinnest body (5 layers of z), not the slab's 4 sites across.
TEST_F(SymmetryTest, ASlabKeepsTheSandBetweenItsFacesAndMeasuresTheWholeBody) {
  const auto warnings = log::warningsIssued().size();
  const std::string text =
      "name: t\nunits: SI\ndp: 0.02\nmaterial: {rho: 1500, E: 5e6, nu: 0.3, phi: 30}\n"
      "time: {end: 0.01, output_interval: 0.01}\n"
      "fills:\n  - {shape: box, min: -0.1 -0.1 0 m, max: 0.1 0.1 0.1 m}\n"
      "walls:\n  - {shape: open_box, min: -0.2 -0.4 0 m, max: 0.2 0.4 0.2 m}\n"
      "symmetry:\n  - {keep: +y, at: -0.04 m}\n  - {keep: -y, at: 0.04 m}\n";
  const auto file = CaseFile::fromString(text, path("slab.yaml"));
  RunParameters params = parseRunParameters(file.root());
  const BuiltScene slab = buildScene(file.root(), params);
  EXPECT_EQ(count(slab, kSand), 10u * 4u * 5u);
  for (const double y : slab.particles.f64(field::kPosition, 1)) {
    EXPECT_GT(y, -0.04 - 2.2 * params.kernelSupportRadius() - 1e-9);
    EXPECT_LT(y, 0.04 + 2.2 * params.kernelSupportRadius() + 1e-9);
  }
  ASSERT_EQ(params.symmetry_planes.size(), 2u);
  EXPECT_TRUE(isSlabPlane(params.symmetry_planes, 0));
  EXPECT_EQ(log::warningsIssued().size(), warnings);
  EXPECT_EQ(slab.parts.front().thinnest.particles, 5);
}

TEST_F(SymmetryTest, APlaneThatDoesNotMirrorTheLatticeIsAnErrorNamingItsKey) {
  EXPECT_THAT(build("symmetry:\n  - {keep: +x, at: 0.01 m}\n"),
              AllOf(HasSubstr("key 'symmetry.0.at'"), HasSubstr("cuts through a layer"),
                    HasSubstr("put it at a multiple of dp, 0 or 0.02 m")));
  EXPECT_THAT(build("symmetry:\n  - {keep: x}\n"),
              AllOf(HasSubstr("key 'symmetry.0.keep'"), HasSubstr("give +x or -x")));
  EXPECT_THAT(build("symmetry:\n  - {keep: +y}\n  - {keep: -y}\n"),
              AllOf(HasSubstr("key 'symmetry.1.keep'"), HasSubstr("must face the first")));
  EXPECT_THAT(build("symmetry:\n  - {keep: +y}\n  - {keep: +y, at: 0.04 m}\n"),
              AllOf(HasSubstr("key 'symmetry.1.keep'"), HasSubstr("must face the first")));
  EXPECT_THAT(build("symmetry:\n  - {keep: +y, at: 0.04 m}\n  - {keep: -y}\n"),
              AllOf(HasSubstr("key 'symmetry.1.keep'"), HasSubstr("keep +y at the lower y")));
  EXPECT_THAT(build("symmetry:\n  - {keep: +y, at: -0.04 m}\n  - {keep: -y, at: 0.04 m}\n"
                    "  - {keep: +y, at: 0.02 m}\n"),
              AllOf(HasSubstr("key 'symmetry.2.keep'"), HasSubstr("at most two")));
  // 0.04 m against the lists' 1.1 x 2.4 dp = 0.0528 m.
  EXPECT_THAT(build("symmetry:\n  - {keep: +y, at: -0.02 m}\n  - {keep: -y, at: 0.02 m}\n"),
              AllOf(HasSubstr("key 'symmetry'"), HasSubstr("0.04 m wide, narrower than"),
                    HasSubstr("at least 0.0528 m apart")));
  EXPECT_THAT(build("boundary: {model: no_slip}\nsymmetry:\n  - {keep: +y}\n"),
              AllOf(HasSubstr("key 'symmetry'"), HasSubstr("boundary: {model: coulomb}")));
  EXPECT_THAT(build("symmetry:\n  - {keep: +x, at: 0.2 m}\n"),
              HasSubstr("lies wholly behind the symmetry planes"));
}

}  // namespace
}  // namespace scree::geometry::test
