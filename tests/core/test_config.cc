// ConfigNode: typed getters, ranges, unknown keys, --set overrides, and the
// exact error messages a user sees.
#include <gtest/gtest.h>

#include "seiche/core/config.h"
#include "seiche/core/errors.h"

using seiche::ConfigNode;
using seiche::InputError;
using seiche::Range;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kScene =
    "name: test\n"
    "time:\n"
    "  end: 2.0\n"
    "  dt: 1.0e-4\n"
    "solid:\n"
    "  plates:\n"
    "    - name: a\n"
    "      elements: [4, 40]\n"
    "      degree: 1\n"
    "      clamped: [bottom]\n";

}  // namespace

TEST(Config, ReadsTypedValues) {
  const ConfigNode root = ConfigNode::load_string(kScene, {}, "s.yaml");
  EXPECT_EQ(root.text("name"), "test");
  const ConfigNode time = root.child("time");
  EXPECT_DOUBLE_EQ(time.number("end", Range::positive()), 2.0);
  EXPECT_DOUBLE_EQ(time.number("dt", Range::positive()), 1e-4);
  EXPECT_DOUBLE_EQ(time.number("dt_factor", 0.5, Range::positive()), 0.5);
  const auto plates = root.child("solid").child("plates").elements();
  ASSERT_EQ(plates.size(), 1u);
  EXPECT_EQ(plates[0].path(), "solid.plates[0]");
  EXPECT_EQ(plates[0].integers("elements", 1, 1000, 2, 2), (std::vector<int>{4, 40}));
  EXPECT_EQ(plates[0].integer("degree", 1, 2), 1);
  EXPECT_EQ(plates[0].texts("clamped"), (std::vector<std::string>{"bottom"}));
  EXPECT_EQ(plates[0].text("name"), "a");
  EXPECT_NO_THROW(root.check_no_unknown_keys());
}

TEST(Config, OutOfRangeNamesPathLineValueAndRange) {
  const ConfigNode root = ConfigNode::load_string(kScene, {}, "s.yaml");
  EXPECT_EQ(error_of([&] { root.child("time").number("end", Range::closed(0.0, 1.0)); }),
            "s.yaml:3: time.end: value 2.0: out of range; allowed: numbers in [0, 1]");
  const auto plate = root.child("solid").child("plates").elements()[0];
  EXPECT_EQ(error_of([&] { plate.integer("degree", 2, 3); }),
            "s.yaml:9: solid.plates[0].degree: value 1: out of range; allowed: integers in [2, 3]");
}

TEST(Config, WrongTypeAndMissingKey) {
  const ConfigNode root = ConfigNode::load_string("name: [1, 2]\ntime: {end: fast}\n", {}, "s.yaml");
  EXPECT_EQ(error_of([&] { root.text("name"); }), "s.yaml:1: name: value [1, 2]: expected a text");
  EXPECT_EQ(error_of([&] { root.child("time").number("end"); }),
            "s.yaml:2: time.end: value fast: expected a number");
  EXPECT_EQ(error_of([&] { root.child("tank"); }), "s.yaml:1: <root>: missing required section 'tank'");
  EXPECT_EQ(error_of([&] { root.child("time").number("dt", Range::positive()); }),
            "s.yaml:2: time: missing required key 'dt' (numbers in (0, inf))");
}

TEST(Config, UnknownKeyIsRejectedWithTheKeysAllowedThere) {
  const ConfigNode root =
      ConfigNode::load_string("name: x\ntime:\n  end: 1\n  edn: 2\n", {}, "s.yaml");
  root.text("name");
  root.child("time").number("end");
  EXPECT_EQ(error_of([&] { root.check_no_unknown_keys(); }),
            "s.yaml:4: time.edn: unknown key 'edn'; allowed here: end");
}

TEST(Config, UnreadSectionIsUnknown) {
  const ConfigNode root = ConfigNode::load_string("name: x\nsolids: {a: 1}\n", {}, "s.yaml");
  root.text("name");
  EXPECT_EQ(error_of([&] { root.check_no_unknown_keys(); }),
            "s.yaml:2: solids: unknown key 'solids'; allowed here: name");
}

TEST(Config, ChoiceListsAllowedValues) {
  const ConfigNode root = ConfigNode::load_string("plane: strian\n", {}, "s.yaml");
  EXPECT_EQ(error_of([&] { root.choice("plane", {"strain", "stress"}, "strain"); }),
            "s.yaml:1: plane: value strian: not allowed; allowed: strain, stress");
}

TEST(Config, SetOverridesValuesAndReportsItsOrigin) {
  const ConfigNode root = ConfigNode::load_string(
      kScene, {"time.end=0.5", "solid.plates[0].elements=[8, 80]", "time.dt_factor=0.9", "fluid.dx=0.003"},
      "s.yaml");
  EXPECT_DOUBLE_EQ(root.child("time").number("end"), 0.5);
  EXPECT_DOUBLE_EQ(root.child("time").number("dt_factor", 1.0), 0.9);
  EXPECT_DOUBLE_EQ(root.child("fluid").number("dx"), 0.003);
  const auto plate = root.child("solid").child("plates").elements()[0];
  EXPECT_EQ(plate.integers("elements", 1, 1000, 2, 2), (std::vector<int>{8, 80}));
  EXPECT_EQ(error_of([&] { root.child("time").number("end", Range::closed(0.0, 0.1)); }),
            "--set: time.end: value 0.5: out of range; allowed: numbers in [0, 0.1]");
}

TEST(Config, SetIntoAMissingListElementIsAnError) {
  EXPECT_EQ(error_of([&] { ConfigNode::load_string(kScene, {"solid.plates[3].degree=2"}, "s.yaml"); }),
            "--set solid.plates[3].degree=2: solid.plates[3] is not an element of a list in the scene");
  EXPECT_EQ(error_of([&] { ConfigNode::load_string(kScene, {"time.end"}, "s.yaml"); }),
            "--set time.end: expected key.path=value");
}

TEST(Config, ResolvedYamlContainsDefaults) {
  const ConfigNode root = ConfigNode::load_string(kScene, {}, "s.yaml");
  root.child("time").number("dt_factor", 0.75, Range::positive());
  const std::string y = root.resolved_yaml();
  EXPECT_NE(y.find("dt_factor: 0.75"), std::string::npos) << y;
  EXPECT_NE(y.find("end: 2.0"), std::string::npos) << y;
}

TEST(Config, InvalidYamlNamesTheLine) {
  EXPECT_EQ(error_of([&] { ConfigNode::load_string("a: 1\nb: [1, 2\n", {}, "s.yaml"); }).substr(0, 9),
            "s.yaml:3:");
}

TEST(Config, RangeDescriptions) {
  EXPECT_EQ(Range::positive().describe(), "numbers in (0, inf)");
  EXPECT_EQ(Range::left_open(0, 1).describe(), "numbers in (0, 1]");
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::non_negative().contains(0.0));
}
