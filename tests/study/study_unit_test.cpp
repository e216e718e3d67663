// SPDX-License-Identifier: Apache-2.0
// The study file, its expansion and its statistics, without running anything: expressions
// against hand-computed values, the Latin hypercube's one point per stratum, the grid's
// order, list entries addressed by name, errors with the study line, bands, separated pairs
// and the Pareto front against brute force.
#include "scree/core/error.h"
#include "scree/study/expand.h"
#include "scree/study/expression.h"
#include "scree/study/sampling.h"
#include "scree/study/study.h"
#include "scree/study/summary.h"
// clang-format off
#include <gmock/gmock.h>
#include <gtest/gtest.h>
// clang-format on
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

namespace scree::study {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(StudyExpression, EvaluatesArithmeticFunctionsAndNames) {
  const std::map<std::string, double> n{{"gap", 0.02}, {"width", 0.01}};
  // The stake rows' columns per row: floor((0.88 + gap) / (width + gap)) = floor(30) = 30.
  EXPECT_EQ(evaluate("floor((0.88 + gap) / (width + gap))", n), 30);
  EXPECT_DOUBLE_EQ(evaluate("-2^2 + 3 * (1 - 4) / 2", n), -4 - 4.5);
  EXPECT_DOUBLE_EQ(evaluate("cosd(60) + sind(30) + max(1, 5, 2) - min(3, 4)", n), 3.0);
  EXPECT_DOUBLE_EQ(evaluate("atand(1)", n), 45.0);
  EXPECT_DOUBLE_EQ(evaluate("sqrt(16) * pi / pi", n), 4.0);
  // Values as the double arithmetic gives them, in the shortest text that reads back.
  EXPECT_EQ(substitute("{0.25 + 4 * gap} 0.45 0.35 m", {{"gap", 0.125}}), "0.75 0.45 0.35 m");
  EXPECT_EQ(substitute("x {0.35 + 2 * gap}", n), "x 0.38999999999999996");
}

TEST(StudyExpression, ErrorsSayWhatAndWhere) {
  const std::map<std::string, double> n{{"gap", 0.02}};
  auto what = [&](const std::string& e) {
    try {
      evaluate(e, n);
    } catch (const std::invalid_argument& x) {
      return std::string(x.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(what("gapp + 1"), HasSubstr("unknown name 'gapp' (the names are: gap, pi)"));
  EXPECT_THAT(what("1 / (gap - 0.02)"), HasSubstr("division by zero"));
  EXPECT_THAT(what("(1 + 2"), HasSubstr("missing ')'"));
  EXPECT_THAT(what("cosine(1)"), HasSubstr("unknown function 'cosine'"));
  EXPECT_THAT(what("1 + "), HasSubstr("a number or name is missing"));
}

TEST(StudyExpression, NumbersReadBackExactly) {
  for (double v : {0.1, 0.02, 1.0 / 3.0, 44.0, -3e-7, 29.999999999999996, 1e300})
    EXPECT_EQ(std::strtod(formatNumber(v).c_str(), nullptr), v) << formatNumber(v);
  EXPECT_EQ(formatNumber(30.0), "30");
  EXPECT_EQ(formatNumber(0.1), "0.1");
}

TEST(StudySampling, LatinHypercubeHasOnePointPerStratumOnEveryAxis) {
  const int n = 7, d = 3;
  const auto points = latinHypercube(n, d, 42);
  ASSERT_EQ(points.size(), 7u);
  for (int j = 0; j < d; ++j) {
    std::set<int> strata;
    for (const auto& p : points) {
      ASSERT_GE(p[j], 0.0);
      ASSERT_LT(p[j], 1.0);
      strata.insert(static_cast<int>(std::floor(p[j] * n)));
    }
    EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "axis " << j;
  }
  // Deterministic: the same seed, the same points; another seed, others.
  EXPECT_EQ(latinHypercube(n, d, 42), points);
  EXPECT_NE(latinHypercube(n, d, 43), points);
}

// Maximin: of the tried hypercubes, the chosen one's closest pair is at least as far apart as
// that of a single try from the same seed's first draw.
TEST(StudySampling, MaximinIsNoWorseThanOneTry) {
  auto closest = [](const std::vector<std::vector<double>>& pts) {
    double best = 1e9;
    for (std::size_t a = 0; a < pts.size(); ++a)
      for (std::size_t b = a + 1; b < pts.size(); ++b) {
        double s = 0;
        for (std::size_t j = 0; j < pts[a].size(); ++j)
          s += (pts[a][j] - pts[b][j]) * (pts[a][j] - pts[b][j]);
        best = std::min(best, s);
      }
    return best;
  };
  EXPECT_GE(closest(latinHypercube(10, 2, 5, 32)), closest(latinHypercube(10, 2, 5, 1)));
}

TEST(StudySampling, NormalQuantileMatchesKnownValues) {
  // Phi^-1 of 0.975 = 1.959963984540054 (tables); symmetric; 0.5 -> 0.
  EXPECT_NEAR(normalQuantile(0.975), 1.959963984540054, 1e-13);
  EXPECT_NEAR(normalQuantile(0.025), -1.959963984540054, 1e-13);
  EXPECT_NEAR(normalQuantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normalQuantile(1e-10), -6.361340902404056, 1e-10);
}

TEST(StudySummary, BandIsMedianAndRange) {
  const auto odd = bandOf({3, 1, 2});
  ASSERT_TRUE(odd);
  EXPECT_EQ(odd->median, 2);
  EXPECT_EQ(odd->low, 1);
  EXPECT_EQ(odd->high, 3);
  EXPECT_EQ(bandOf({4, 1, 3, 2})->median, 2.5);
  EXPECT_FALSE(bandOf({}));
  // Separated only where the bands do not overlap.
  const std::vector<std::optional<Band>> bands{Band{5, 4, 6, 3}, Band{2, 1, 3, 3},
                                               Band{3.5, 2.5, 4.5, 3}, std::nullopt};
  const auto pairs = separatedPairs(bands);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].higher, 0u);
  EXPECT_EQ(pairs[0].lower, 1u);
}

// The front against brute force on random points: a point is on it exactly when no other is
// at least as good on both objectives and better on one.
TEST(StudySummary, ParetoFrontMatchesBruteForce) {
  SplitMix64 rng(3);
  std::vector<std::vector<std::optional<double>>> pts;
  for (int i = 0; i < 60; ++i)
    pts.push_back({std::round(rng.uniform() * 10), std::round(rng.uniform() * 10)});
  pts.push_back({std::nullopt, 0.0});             // incomplete: never on the front
  const auto front = paretoFront(pts, {+1, -1});  // maximise the first, minimise the second
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j + 1 < pts.size(); ++j)
      if (j != i && *pts[j][0] >= *pts[i][0] && *pts[j][1] <= *pts[i][1] &&
          (*pts[j][0] > *pts[i][0] || *pts[j][1] < *pts[i][1]))
        dominated = true;
    EXPECT_EQ(std::find(front.begin(), front.end(), i) != front.end(), !dominated) << i;
  }
  EXPECT_EQ(std::find(front.begin(), front.end(), pts.size() - 1), front.end());
}

class StudyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("scree_study_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "geo");
    std::ofstream(dir_ / "case.yaml") << "name: c\nunits: SI\ndp: 0.01\n"
                                         "walls:\n  - name: floor\n    shape: floor\n"
                                         "    radius: 1\n  - name: stakes\n    shape: mesh\n"
                                         "    file: geo/s.stl\n";
    std::ofstream(dir_ / "geo" / "s.geo") << "If (!Exists(w)) w = 1; EndIf\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) const {
    const auto p = (dir_ / "study.yaml").string();
    std::ofstream(p) << text;
    return p;
  }
  // The error of loading and expanding a study, or "" when it has none.
  std::string error(const std::string& text) const {
    try {
      expandStudy(loadStudy(write(text)));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(StudyFile, GridRunsInOrderWithNamedListEntriesAndDerivedKeys) {
  const auto s =
      loadStudy(write("base: case.yaml\n"
                      "set:\n  walls.stakes.file: geo/s.geo\n"
                      "parameters:\n"
                      "  width:\n    key: walls.stakes.geo_parameters.w\n"
                      "    values: [1 cm, 3 cm]\n"
                      "  phi:\n    key: material.phi\n    range: [30 deg, 34 deg]\n"
                      "    step: 2 deg\n"
                      "derived:\n  walls.stakes.geo_parameters.n: floor(0.9 / width)\n"));
  const auto e = expandStudy(s);
  ASSERT_EQ(e.designs.size(), 6u);  // 2 x 3, the first parameter varying slowest
  ASSERT_EQ(e.runs.size(), 6u);
  EXPECT_EQ(e.runs[0].id, "d000_s00");
  EXPECT_EQ(*e.designs[1].values[0].number, 0.01);
  EXPECT_EQ(*e.designs[1].values[1].number, 32);
  EXPECT_EQ(*e.designs[3].values[0].number, 0.03);
  const auto& a = e.runs[4].assignments;  // width 3 cm, phi 32 deg
  ASSERT_EQ(a.size(), 4u);
  // The file is relative to the base case's folder; the named wall (index 1) goes by its name
  // to sphprep, which resolves names itself.
  EXPECT_EQ(a[0].text(), "walls.stakes.file=geo/s.geo");
  EXPECT_EQ(a[0].resolved, "walls.1.file");
  EXPECT_EQ(a[0].line, 3);
  EXPECT_EQ(a[1].text(), "walls.stakes.geo_parameters.w=0.03 m");
  EXPECT_EQ(a[2].text(), "material.phi=32 deg");
  EXPECT_EQ(a[3].text(), "walls.stakes.geo_parameters.n=30");
  EXPECT_EQ(a[3].origin, "derived");
  // Every entry by its index where asked; an entry known by its default name (wall0, it has
  // no name:) always goes by its index.
  EXPECT_EQ(expandStudy(s, ListNames::as_index).runs[4].assignments[0].text(),
            "walls.1.file=geo/s.geo");
}

TEST_F(StudyFile, AnEntryWithoutANameGoesByItsIndex) {
  std::ofstream(dir_ / "case.yaml") << "name: c\nunits: SI\ndp: 0.01\nwalls:\n"
                                       "  - shape: floor\n    radius: 1\n"
                                       "  - {name: stakes, shape: floor, radius: 2}\n";
  const auto e = expandStudy(loadStudy(
      write("base: case.yaml\nparameters:\n  r: {key: walls.wall0.radius, values: [3 m]}\n")));
  EXPECT_EQ(e.runs[0].assignments[0].text(), "walls.0.radius=3 m");
}

// A list set whole (regions) goes to sphprep as one line of flow YAML (sphprep appends each
// --set to the case text as a comment line), and its entries are then addressed by name; a
// command-line setting comes after the study's own.
TEST_F(StudyFile, ListsSetWholeAreOneLineAndTheirEntriesHaveNames) {
  auto s =
      loadStudy(write("base: case.yaml\n"
                      "set:\n  regions:\n    - name: area1\n      min: 0 0 0 m\n"
                      "      max: 1 1 1 m\n    - {name: area2, min: 1 0 0 m, max: 2 1 1 m}\n"
                      "parameters:\n  x:\n    key: regions.area2.max\n"
                      "    values: [3 1 1 m]\n"));
  addCommandLineSetting(s, "dp=20mm");
  const auto e = expandStudy(s);
  const auto& a = e.runs[0].assignments;
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].text(),
            "regions=[{name: area1, min: 0 0 0 m, max: 1 1 1 m}, {name: area2, min: 1 0 0 m, max: "
            "2 1 1 m}]");
  EXPECT_EQ(a[1].text(), "dp=20mm");
  EXPECT_EQ(a[1].line, 0);
  EXPECT_EQ(a[2].text(), "regions.area2.max=3 1 1 m");
  EXPECT_EQ(a[2].resolved, "regions.1.max");
}

TEST_F(StudyFile, UncertainInputsGetTheSameSamplesInEveryDesign) {
  const auto s =
      loadStudy(write("base: case.yaml\n"
                      "parameters:\n  e:\n    key: material.E\n"
                      "    values: [1 MPa, 2 MPa]\n"
                      "uncertain:\n  delta:\n    key: boundary.friction_angle\n"
                      "    uniform: [24 deg, 32 deg]\n    source: test\n"
                      "samples: 4\nseed: 9\n"));
  const auto e = expandStudy(s);
  ASSERT_EQ(e.runs.size(), 8u);
  std::set<int> strata;
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(e.runs[static_cast<std::size_t>(k)].uncertain,
              e.runs[static_cast<std::size_t>(4 + k)].uncertain);
    const double x = e.runs[static_cast<std::size_t>(k)].uncertain[0];
    EXPECT_GE(x, 24);
    EXPECT_LT(x, 32);
    strata.insert(static_cast<int>((x - 24) / 2));  // one sample in each 2 deg quarter
  }
  EXPECT_EQ(strata.size(), 4u);
  EXPECT_EQ(e.runs[5].id, "d001_s01");
}

TEST_F(StudyFile, SampledDesignDrawsFromRangesAndLists) {
  const auto s =
      loadStudy(write("base: case.yaml\ndesign: {sample: 5}\nseed: 2\n"
                      "parameters:\n  gap:\n    key: material.nu\n"
                      "    range: [0.1, 0.3]\n"
                      "  model:\n    key: boundary.model\n"
                      "    values: [no_slip, coulomb]\n"));
  const auto e = expandStudy(s);
  ASSERT_EQ(e.designs.size(), 5u);
  std::set<int> strata;
  for (const auto& d : e.designs) {
    ASSERT_TRUE(d.values[0].number);
    strata.insert(static_cast<int>((*d.values[0].number - 0.1) / 0.04));
    EXPECT_TRUE(d.values[1].text == "no_slip" || d.values[1].text == "coulomb");
  }
  EXPECT_EQ(strata.size(), 5u);
  EXPECT_EQ(expandStudy(s).designs[3].values[0].number, e.designs[3].values[0].number);
}

TEST_F(StudyFile, BadStudiesNameTheLine) {
  EXPECT_THAT(error("base: case.yaml\nparamters:\n  x: {key: dp, values: [1]}\n"),
              HasSubstr("study.yaml:2: key 'paramters': unknown key"));
  EXPECT_THAT(error("base: case.yaml\nparameters:\n  x:\n    key: dp\n    values: []\n"),
              HasSubstr("study.yaml:5: key 'parameters.x.values': the list of values is empty"));
  EXPECT_THAT(error("base: case.yaml\nparameters:\n  x:\n    key: dp\n    range: [3 cm, 1 cm]\n"
                    "    step: 1 cm\n"),
              HasSubstr("study.yaml:5: key 'parameters.x.range': the range is empty"));
  EXPECT_THAT(error("base: case.yaml\nparameters:\n  x:\n    key: dp\n    range: [1 cm, 3 cm]\n"
                    "    count: 0\n"),
              HasSubstr("study.yaml:6: key 'parameters.x.count': the range is empty"));
  EXPECT_THAT(error("base: case.yaml\nparameters:\n  x:\n    key: dp\n    range: [1 cm, 3 cm]\n"),
              HasSubstr("a range in a grid needs count: or step:"));
  EXPECT_THAT(error("base: case.yaml\nparameters:\n  x:\n    key: walls.stakse.file\n"
                    "    values: [geo/s.geo]\n"),
              HasSubstr("study.yaml:3: key 'parameters.x.key': case key 'walls.stakse.file': "
                        "'walls' has no entry named 'stakse' (its entries: floor, stakes)"));
  EXPECT_THAT(error("base: case.yaml\nparameters:\n  x:\n    key: walls.99999999999999999999.file\n"
                    "    values: [geo/s.geo]\n"),
              HasSubstr("'walls' has 2 entries: no index 99999999999999999999"));
  EXPECT_THAT(error("base: case.yaml\nparameters:\n  x:\n    key: dp.value\n    values: [1]\n"),
              HasSubstr("'dp' is a single value, not a section"));
  EXPECT_THAT(error("base: case.yaml\nparameters:\n  x:\n    key: dp\n    values: [2 cn]\n"),
              HasSubstr("study.yaml:5: key 'parameters.x.values': '2 cn'"));
  EXPECT_THAT(error("base: case.yaml\nparameters:\n  x:\n    key: dp\n    values: [1 cm, 2 s]\n"),
              HasSubstr("give every value in one dimension"));
  EXPECT_THAT(error("base: case.yaml\nparameters:\n  x: {key: dp, values: [1 cm]}\n"
                    "derived:\n  material.phi: 30 + y\n"),
              HasSubstr("study.yaml:5: key 'derived.material.phi': expression '30 + y': unknown "
                        "name 'y'"));
  EXPECT_THAT(error("base: case.yaml\nparameters:\n  x: {key: dp, values: [1 cm]}\n"
                    "uncertain:\n  d: {key: material.phi, uniform: [30 deg, 32 deg]}\n"
                    "samples: 2\n"),
              HasSubstr("study.yaml:5: key 'uncertain.d': no 'source:'"));
  EXPECT_THAT(error("base: case.yaml\nparameters:\n  x: {key: dp, values: [1 cm]}\n"
                    "uncertain:\n  d: {key: material.phi, uniform: [30 deg, 32 deg], source: s}\n"),
              HasSubstr("say how many samples"));
  EXPECT_THAT(error("base: nocase.yaml\nparameters:\n  x: {key: dp, values: [1 cm]}\n"),
              HasSubstr("study.yaml:1: key 'base': no such case file"));
  EXPECT_THAT(error("base: case.yaml\nset:\n  walls.stakes.file: geo/none.geo\n"
                    "parameters:\n  x: {key: dp, values: [1 cm]}\n"),
              HasSubstr("study.yaml:3: key 'set.walls.stakes.file': no such file"));
  EXPECT_EQ(error("base: case.yaml\nparameters:\n  x: {key: dp, values: [1 cm]}\n"), "");
}

}  // namespace
}  // namespace scree::study
