// SPDX-License-Identifier: Apache-2.0
// A part's `geo_parameters:` reach gmsh before it reads the .geo source: checked against the
// closed-form volume of the solid the numbers describe (the stake rows' boxes, the wedge's
// tetrahedron), against leaking into the next file, and on bad names and values.
#include "geometry_test_util.h"
#include "scree/core/error.h"
#include "scree/geometry/mesh_parts.h"
#include "scree/geometry/scene_builder.h"
// clang-format off
#include <gmock/gmock.h>
// clang-format on

namespace scree::geometry::test {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::string kGeometry = SCREE_GEOMETRY_DIR;
const std::string kStakes = kGeometry + "/stake_rows/stakes_case2.geo";
const std::string kWedge = kGeometry + "/wedge/wedge.geo";
constexpr double kPi = 3.14159265358979323846;

class GeoParameters : public ScratchTest {
 protected:
  // The mesh of a wall entry read as sphprep reads it, and its enclosed volume.
  double wallVolume(const std::string& entry, MeshPartReport& report) const {
    const auto file = caseWith("walls", entry);
    loadMeshPart(file.root().list("walls")[0], 0.005, report);
    EXPECT_TRUE(report.check.closed());
    return report.check.signed_volume;
  }
  std::string wallError(const std::string& entry) const {
    const auto file = caseWith("walls", entry);
    MeshPartReport report;
    try {
      loadMeshPart(file.root().list("walls")[0], 0.005, report);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for " << entry;
    return {};
  }
};

// The tetrahedral wedge: base triangle W x L on the plane, apex H above its back edge, so
// V = W L H / 6 with L = (W/2) / tan(half angle) (wedge.geo's own construction).
double wedgeVolume(double width, double height, double half_angle_deg) {
  return width * (0.5 * width / std::tan(half_angle_deg * kPi / 180.0)) * height / 6.0;
}

TEST_F(GeoParameters, NamesAreTheOnesTheFileTestsWithExists) {
  EXPECT_THAT(geoParameterNames(kStakes),
              ElementsAre("angle_lower", "s_obst", "a_col", "gap", "gap_row", "H_col", "n_rows",
                          "n_cols", "staggered", "mesh_size"));
  write("c.geo",
        "// If (!Exists(in_a_comment)) x = 1; EndIf\n/* Exists(in_a_block)\n*/\n"
        "If (!Exists (spaced) ) spaced = 2; EndIf\nplain = 3;\n");
  EXPECT_THAT(geoParameterNames(path("c.geo")), ElementsAre("spaced"));
}

// Case 1's layout (1 cm columns 1 cm apart) laid as wall particles at dp 10 mm: the columns'
// faces fall on the lattice's sites, each face gets its own particles and the gaps are
// bridged (the study's rows were solid, docs/studies.md); the particles hold twice the
// columns' volume and sphprep warns. At dp 5 mm, and case 2's 2 cm layout at dp 10 mm, the
// columns and gaps are two spacings across: no warning.
TEST_F(GeoParameters, StakesOneSpacingWideAreReportedAsUnresolved) {
  auto warned = [&](const std::string& parameters, double dp) {
    const auto file = caseWith("walls", "shape: mesh\n    file: " + kStakes + parameters);
    MeshPartReport report;
    EXPECT_FALSE(meshWallPoints(file.root().list("walls")[0], dp, 3, report).empty());
    for (const auto& w : report.warnings)
      if (w.find("times the solid's volume") != std::string::npos) return true;
    return false;
  };
  const std::string case1 =
      "\n    geo_parameters: {a_col: 1 cm, gap: 0.01, gap_row: 10 mm, n_cols: 44}";
  EXPECT_TRUE(warned(case1, 0.01));
  EXPECT_FALSE(warned(case1, 0.005));
  EXPECT_FALSE(warned("", 0.01));
}

// The stake rows as separate pieces: the mesh of case 2's layout is 3 x 22 boxes, and at dp
// 10 mm its particles make 66 bodies, one per stake; case 1's 3 x 44 boxes 1 cm apart make one
// body at dp 10 mm (the gaps closed, which sphprep reports and sphstudy marks), and 132 at
// dp 5 mm.
TEST_F(GeoParameters, StakesWhoseGapsCloseAreFewerBodiesThanPieces) {
  auto pieces_and_bodies = [&](const std::string& parameters, double dp) {
    const auto file = caseWith("walls", "shape: mesh\n    file: " + kStakes + parameters);
    MeshPartReport report;
    const auto points = meshWallPoints(file.root().list("walls")[0], dp, 3, report);
    return std::pair{report.check.shells, thinnestBody(points, dp).bodies};
  };
  const std::string case1 =
      "\n    geo_parameters: {a_col: 1 cm, gap: 0.01, gap_row: 10 mm, n_cols: 44}";
  EXPECT_EQ(pieces_and_bodies("", 0.01), std::pair(std::size_t{66}, std::size_t{66}));
  EXPECT_EQ(pieces_and_bodies(case1, 0.01), std::pair(std::size_t{132}, std::size_t{1}));
  EXPECT_EQ(pieces_and_bodies(case1, 0.005), std::pair(std::size_t{132}, std::size_t{132}));
}

// Case 1's layout made from case 2's source: 3 rows of 44 boxes 1 cm square and 5 cm high.
TEST_F(GeoParameters, StakeLayoutHasTheVolumeOfItsColumns) {
  MeshPartReport as_is;
  EXPECT_NEAR(wallVolume("shape: mesh\n    file: " + kStakes, as_is), 66 * 0.02 * 0.02 * 0.05,
              1e-9);
  MeshPartReport varied;
  const double v = wallVolume("shape: mesh\n    file: " + kStakes +
                                  "\n    geo_parameters: {a_col: 1 cm, gap: 0.01, gap_row: 10 mm,"
                                  " n_cols: 44}",
                              varied);
  EXPECT_NEAR(v, 3 * 44 * 0.01 * 0.01 * 0.05, 1e-9);
  bool noted = false;
  for (const auto& n : varied.notes)
    noted = noted || n.find("gmsh parameters: a_col = 0.01, gap = 0.01") != std::string::npos;
  EXPECT_TRUE(noted);
  // Staggered: every second row one column fewer (44, 43, 44).
  MeshPartReport staggered;
  EXPECT_NEAR(
      wallVolume("shape: mesh\n    file: " + kStakes + "\n    geo_parameters: {staggered: 1}",
                 staggered),
      (22 + 21 + 22) * 0.02 * 0.02 * 0.05, 1e-9);
}

// A length is converted to the part's units (the file's numbers are in them); an angle goes
// in degrees.
TEST_F(GeoParameters, LengthsFollowThePartsUnitsAndAnglesGoInDegrees) {
  MeshPartReport in_mm;
  // The same wedge read as a file in millimetres: 120 mm wide is the number 120.
  const double v =
      wallVolume("shape: mesh\n    file: " + kWedge +
                     "\n    units: mm\n    geo_parameters: {x_tip: 500 mm, W_w: 0.12 m,"
                     " H_w: 5 cm, half_ang: 0.7853981633974483 rad, mesh_size: 50 mm}",
                 in_mm);
  EXPECT_NEAR(v, wedgeVolume(0.12, 0.05, 45.0), 1e-12);
}

// Numbers given to one file are gone for the next: a second .geo of the same process (another
// wall of the case) sees its own defaults.
TEST_F(GeoParameters, DoNotLeakIntoTheNextFile) {
  MeshPartReport first, second;
  EXPECT_NEAR(
      wallVolume("shape: mesh\n    file: " + kWedge + "\n    geo_parameters: {half_ang: 45}",
                 first),
      wedgeVolume(0.12, 0.05, 45.0), 1e-12);
  EXPECT_NEAR(wallVolume("shape: mesh\n    file: " + kWedge, second), wedgeVolume(0.12, 0.05, 30.0),
              1e-12);
}

TEST_F(GeoParameters, AnUnknownNameIsAnErrorListingTheParameters) {
  const std::string what =
      wallError("shape: mesh\n    file: " + kWedge + "\n    geo_parameters: {half_angle: 40}");
  EXPECT_THAT(what, HasSubstr("key 'walls.0.geo_parameters.half_angle'"));
  EXPECT_THAT(what, HasSubstr("'half_angle' is not a parameter of"));
  EXPECT_THAT(what, HasSubstr("x_tip, W_w, H_w, half_ang, mesh_size"));
}

TEST_F(GeoParameters, AVariantGmshCannotMakeIsAnErrorNamingTheValues) {
  const std::string what =
      wallError("shape: mesh\n    file: " + kStakes + "\n    geo_parameters: {a_col: 0}");
  EXPECT_THAT(what, HasSubstr("gmsh cannot make it with a_col = 0"));
  EXPECT_THAT(what, HasSubstr("Degenerate box"));
}

TEST_F(GeoParameters, BadValuesAndFilesAreErrors) {
  EXPECT_THAT(wallError("shape: mesh\n    file: " + kWedge + "\n    geo_parameters: {W_w: 2 kg}"),
              HasSubstr("a .geo parameter is a plain number (as the file writes it), a length"));
  const std::string stl = kGeometry + "/wedge/wedge.stl";
  EXPECT_THAT(wallError("shape: mesh\n    file: " + stl + "\n    geo_parameters: {W_w: 0.1}"),
              HasSubstr("only a gmsh .geo source takes parameters"));
}

}  // namespace
}  // namespace scree::geometry::test
