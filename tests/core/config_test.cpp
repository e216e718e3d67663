// SPDX-License-Identifier: Apache-2.0
// Case files (config.h): units: SI and explicit, typed accessors with bounds, model names as
// enums (ConfigNode::choice), --set overrides, unknown keys, and that every error names the
// file, the line or the --set, and the key. (Walls addressed by name in --set have their own
// tests.)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "scree/core/config.h"
#include "scree/core/error.h"
#include "scree/core/models.h"

namespace scree {
namespace {

// The message of the InputError that `f` throws ("" if none).
template <class F>
std::string inputError(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, UnitsSiMakesBareNumbersSiAndAnglesDegrees) {
  const CaseFile c =
      CaseFile::fromString("units: SI\nrho: 2600\nphi: 30\nlen: 5 mm\ng: 0 0 -9.81\n", "case.yaml");
  const ConfigNode r = c.root();
  EXPECT_DOUBLE_EQ(r.quantity("rho", dim::kDensity), 2600);
  EXPECT_DOUBLE_EQ(r.quantity("phi", dim::kAngle), 30 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(r.quantity("len", dim::kLength), 0.005);  // a unit may still be given
  const auto g = r.vector3("g", dim::kAcceleration);
  EXPECT_DOUBLE_EQ(g[2], -9.81);
}

TEST(Config, UnitsExplicitNeedsAUnitOnEveryQuantity) {
  const CaseFile c = CaseFile::fromString("units: explicit\nrho: 2600\nE: 5 m\n", "case.yaml");
  const std::string m = inputError([&] { c.root().quantity("rho", dim::kDensity); });
  EXPECT_NE(m.find("case.yaml:2: key 'rho': '2600' needs a unit of kg m^-3"), std::string::npos)
      << m;
  EXPECT_NE(m.find("e.g. '2600 kg/m^3'"), std::string::npos) << m;
  const std::string w = inputError([&] { c.root().quantity("E", dim::kPressure); });
  EXPECT_NE(w.find("'5 m' has unit of m but kg m^-1 s^-2 is expected"), std::string::npos) << w;
}

TEST(Config, TheUnitsKeyIsRequiredAndNamesItsChoices) {
  const std::string m = inputError([] { CaseFile::fromString("name: a\n", "case.yaml"); });
  EXPECT_NE(m.find("key 'units'"), std::string::npos) << m;
  const std::string bad =
      inputError([] { CaseFile::fromString("units: imperial\n", "case.yaml"); });
  EXPECT_NE(bad.find("unknown units 'imperial'; valid names are: SI, explicit"), std::string::npos)
      << bad;
}

TEST(Config, BoundsAreCheckedWithTheRangeInTheMessage) {
  const CaseFile c = CaseFile::fromString("units: SI\ndp: -1\nnu: 0.7\nn: 3\n", "case.yaml");
  const std::string m =
      inputError([&] { c.root().quantity("dp", dim::kLength, Bounds::positive()); });
  EXPECT_NE(
      m.find("case.yaml:2: key 'dp': value -1 m is out of range: it must be greater than 0 m"),
      std::string::npos)
      << m;
  const std::string n = inputError([&] { c.root().number("nu", Bounds::closed(-1, 0.5)); });
  EXPECT_NE(n.find("between -1 and 0.5"), std::string::npos) << n;
  EXPECT_EQ(c.root().integer("n", 0, Bounds::closed(0, 5)), 3);
  EXPECT_EQ(c.root().integer("absent", 7, Bounds{}), 7);
}

TEST(Config, AModelNameBecomesItsEnumAndAnUnknownOneListsTheValidNames) {
  const CaseFile c = CaseFile::fromString(
      "units: SI\nboundary:\n  model: coulomb\ndensity:\n  model: sumation\n", "case.yaml");
  EXPECT_EQ(c.root().child("boundary").choice<WallModel>("model"), WallModel::coulomb);
  const std::string m =
      inputError([&] { c.root().child("density").choice<DensityModel>("model"); });
  EXPECT_NE(m.find("case.yaml:5: key 'density.model': unknown density model 'sumation'; valid "
                   "names are: summation, continuity"),
            std::string::npos)
      << m;
  // Absent: the fallback, and the key counts as read.
  EXPECT_EQ(c.root().child("boundary").choice("absent", Integrator::predictor_corrector),
            Integrator::predictor_corrector);
}

TEST(Config, EveryKeyMustBeReadAndPostAndRegionsAreLeftToSphpost) {
  const CaseFile c = CaseFile::fromString(
      "units: SI\nname: a\nmaterial:\n  rho: 1\n  colour: red\npost: {origin: 0 0 0}\n",
      "case.yaml");
  c.root().string("name");
  c.root().child("material").quantity("rho", dim::kDensity);
  const std::string m = inputError([&] { c.requireAllUsed(); });
  EXPECT_NE(m.find("case.yaml:5: key 'material.colour': unknown key"), std::string::npos) << m;
  c.root().child("material").string("colour");
  EXPECT_NO_THROW(c.requireAllUsed());  // post: is sphpost's
}

TEST(Config, SetOverridesAValueAndErrorsNameTheAssignment) {
  const std::string text = "units: explicit\nmaterial:\n  rho: 2600 kg/m^3\n";
  const CaseFile c = CaseFile::fromString(text, "case.yaml", {"material.rho=-1"});
  // A bare number from --set is SI even in a units: explicit case.
  const std::string m = inputError(
      [&] { c.root().child("material").quantity("rho", dim::kDensity, Bounds::positive()); });
  EXPECT_NE(m.find("case.yaml (--set material.rho=-1): key 'material.rho': value -1 kg/m^3 is "
                   "out of range"),
            std::string::npos)
      << m;
  const CaseFile ok = CaseFile::fromString(text, "case.yaml", {"material.rho=1500"});
  EXPECT_DOUBLE_EQ(ok.root().child("material").quantity("rho", dim::kDensity), 1500);
  // A new key and a new section from --set.
  const CaseFile added = CaseFile::fromString(text, "case.yaml", {"time.end=2"});
  EXPECT_DOUBLE_EQ(added.root().child("time").quantity("end", dim::kTime), 2);
  // The text records the overrides, so the hash tells the runs apart.
  EXPECT_NE(ok.text().find("# --set material.rho=1500"), std::string::npos);
  EXPECT_NE(ok.hash(), CaseFile::fromString(text, "case.yaml").hash());
  EXPECT_EQ(ok.hash(), CaseFile::fromString(text, "case.yaml", {"material.rho=1500"}).hash());
  EXPECT_EQ(ok.hash().size(), 16u);
}

TEST(Config, MalformedSetAssignmentsAreErrors) {
  const std::string text = "units: SI\nmaterial:\n  rho: 2600\nlist: [1, 2]\n";
  auto err = [&](const std::string& set) {
    return inputError([&] { CaseFile::fromString(text, "case.yaml", {set}); });
  };
  EXPECT_NE(err("material.rho").find("--set expects KEY=VALUE"), std::string::npos);
  EXPECT_NE(err("material..rho=1").find("empty part"), std::string::npos);
  EXPECT_NE(err("material.rho.x=1").find("--set cannot go inside 'material.rho'"),
            std::string::npos);
  EXPECT_NE(err("list.5=1").find("past the end"), std::string::npos);
  // An index too long for std::size_t is past the end too, not an overflow (found by fuzzing).
  EXPECT_NE(err("list.99999999999999999999999=1").find("past the end"), std::string::npos);
  EXPECT_NE(err("material.rho=[1").find("not valid YAML"), std::string::npos);
}

TEST(Config, AMisspeltRequiredKeyGetsASuggestion) {
  const CaseFile c = CaseFile::fromString("units: SI\nmaterial:\n  rhoo: 1\n", "case.yaml");
  const std::string m =
      inputError([&] { c.root().child("material").quantity("rho", dim::kDensity); });
  EXPECT_NE(m.find("key 'material.rho': required value is missing"), std::string::npos) << m;
  EXPECT_NE(m.find("this section has 'rhoo' (line 3): is it misspelt 'rho'?"), std::string::npos)
      << m;
}

TEST(Config, VectorsTakeOneUnitForAllOrOnePerComponent) {
  const CaseFile c = CaseFile::fromString(
      "units: explicit\na: 0 0 -9.81 m/s^2\nb: [1, 2, 3 mm]\nc: [1 m, 2 m, 3 m]\nd: 1 2\n"
      "e: [1 m, 2 s, 3 m]\n",
      "case.yaml");
  const ConfigNode r = c.root();
  EXPECT_DOUBLE_EQ(r.vector3("a", dim::kAcceleration)[2], -9.81);
  const auto b = r.vector3("b", dim::kLength);
  EXPECT_DOUBLE_EQ(b[0], 1e-3);  // the last component's unit applies to all
  EXPECT_DOUBLE_EQ(b[2], 3e-3);
  EXPECT_DOUBLE_EQ(r.vector3("c", dim::kLength)[1], 2);
  EXPECT_NE(inputError([&] { r.vector3("d", dim::kLength); }).find("expected three components"),
            std::string::npos);
  EXPECT_NE(inputError([&] { r.vector3("e", dim::kLength); }).find("component 1 has unit of s"),
            std::string::npos);
  EXPECT_EQ(r.vector3("absent", dim::kLength, {1, 2, 3})[2], 3);
}

TEST(Config, BooleansIntegersAndStringsAreTyped) {
  const CaseFile c = CaseFile::fromString(
      "units: SI\nflag: true\nother: maybe\nn: 2.5\ns: [a]\nx: abc\n", "case.yaml");
  const ConfigNode r = c.root();
  EXPECT_TRUE(r.boolean("flag", false));
  EXPECT_NE(inputError([&] { r.boolean("other", false); }).find("expected true or false"),
            std::string::npos);
  EXPECT_NE(inputError([&] { r.integer("n", 0, Bounds{}); }).find("expected a whole number"),
            std::string::npos);
  EXPECT_NE(inputError([&] { r.string("s"); }).find("expected a single value"), std::string::npos);
  EXPECT_NE(inputError([&] { r.number("x"); }).find("expected a plain number, got 'abc'"),
            std::string::npos);
  EXPECT_EQ(r.string("absent", "fallback"), "fallback");
}

TEST(Config, MalformedFilesAreErrorsWithTheLine) {
  EXPECT_NE(
      inputError([] { CaseFile::fromString("", "e.yaml"); }).find("e.yaml: the case file is empty"),
      std::string::npos);
  EXPECT_NE(inputError([] {
              CaseFile::fromString("- a\n- b\n", "l.yaml");
            }).find("a case file is a map of sections"),
            std::string::npos);
  EXPECT_NE(inputError([] {
              CaseFile::fromString("units: SI\na:\n  b: 1\n c: 2\n", "i.yaml");
            }).find("malformed YAML"),
            std::string::npos);
  EXPECT_NE(inputError([] { CaseFile::load("/no/such/case.yaml"); }).find("cannot open"),
            std::string::npos);
}

}  // namespace
}  // namespace scree
