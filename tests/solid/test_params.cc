// The `solid:` section: every bad input is one InputError with the exact
// message (file, line, YAML path, value, what is allowed); good input is read
// with its defaults.
#include <gtest/gtest.h>

#include <string>

#include "seiche/core/config.h"
#include "seiche/core/errors.h"
#include "seiche/solid/solid.h"

using namespace seiche;
using namespace seiche::solid;

namespace {

const char* kGood = R"(solid:
  plane: strain
  material: {model: saint_venant_kirchhoff, youngs_modulus: 1.0e7, poisson_ratio: 0.3, density: 2000}
  integrator: {type: wilson_theta, theta: 1.42}
  damping: {ratio: 0.08}
  plates:
    - name: plate
      thickness: 0.003
      height: 0.08
      base_center: [0.15, 0.0]
      elements: [4, 40]
)";

// Replaces the first occurrence of `from` in the good scene by `to`.
std::string edit(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

std::string error_of(const std::string& yaml) {
  try {
    ConfigNode root = ConfigNode::load_string(yaml);
    SceneCommon common;
    read_solid_params(root.child("solid"), common);
    root.check_no_unknown_keys();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(SolidParams, GoodSectionWithDefaults) {
  ConfigNode root = ConfigNode::load_string(kGood);
  SceneCommon common;
  const SolidParams p = read_solid_params(root.child("solid"), common);
  root.check_no_unknown_keys();
  ASSERT_EQ(p.plates.size(), 1u);
  EXPECT_EQ(p.plates[0].degree, 1);
  EXPECT_TRUE(p.plates[0].clamped[static_cast<int>(PlateEdge::bottom)]);
  EXPECT_FALSE(p.plates[0].clamped[static_cast<int>(PlateEdge::top)]);
  EXPECT_EQ(p.plates[0].tip_edge, PlateEdge::top);  // opposite the clamped base
  EXPECT_EQ(p.damping.kind, DampingParams::Kind::ratio_auto);
  EXPECT_DOUBLE_EQ(p.integrator.theta, 1.42);
  EXPECT_EQ(p.newton.max_iterations, 25);
  EXPECT_TRUE(p.plates[0].static_start);
}

TEST(SolidParams, DampingAtOneFrequencyByMassOrStiffness) {
  for (const std::string prop : {"mass", "stiffness"}) {
    ConfigNode root = ConfigNode::load_string(
        edit("{ratio: 0.08}", "{ratio: 0.08, frequency: 2.0, proportional_to: " + prop + "}"));
    SceneCommon common;
    const SolidParams p = read_solid_params(root.child("solid"), common);
    root.check_no_unknown_keys();
    EXPECT_EQ(p.damping.kind, prop == "mass" ? DampingParams::Kind::ratio_mass_only
                                             : DampingParams::Kind::ratio_stiffness_only);
    PlateSystem plate(p, 0, common);
    plate.initialize();
    const double w = 2.0 * 3.14159265358979323846 * 2.0;  // the ratio is 0.08 at 2 Hz either way
    EXPECT_NEAR(0.5 * (plate.rayleigh_alpha() / w + plate.rayleigh_beta() * w), 0.08, 1e-12) << prop;
    EXPECT_EQ(prop == "mass" ? plate.rayleigh_beta() : plate.rayleigh_alpha(), 0.0) << prop;
  }
  // Without a frequency: at the plate's own first frequency (initial state).
  ConfigNode root = ConfigNode::load_string(edit("{ratio: 0.08}", "{ratio: 0.08, proportional_to: mass}"));
  SceneCommon common;
  const SolidParams p = read_solid_params(root.child("solid"), common);
  PlateSystem plate(p, 0, common);
  plate.initialize();
  const double w1 = 2.0 * 3.14159265358979323846 * plate.natural_frequencies(1)[0];
  EXPECT_NEAR(plate.rayleigh_alpha() / (2.0 * w1), 0.08, 1e-9);
  EXPECT_EQ(plate.rayleigh_beta(), 0.0);
}

struct BadCase {
  const char* label;
  std::string yaml;
  std::string message;
};

class SolidBadSection : public ::testing::TestWithParam<BadCase> {};

TEST_P(SolidBadSection, GivesTheExactError) { EXPECT_EQ(error_of(GetParam().yaml), GetParam().message); }

INSTANTIATE_TEST_SUITE_P(
    Solid, SolidBadSection,
    ::testing::Values(
        BadCase{"UnknownKey", edit("      height: 0.08", "      height: 0.08\n      heigth: 0.08"), 
                "<string>:10: solid.plates[0].heigth: unknown key 'heigth'; allowed here: base_center, clamped, degree, elements, height, initial, monitors, name, thickness, tip, tip_load, tractions"},
        BadCase{"ElementsOutOfRange", edit("[4, 40]", "[0, 40]"), 
                "<string>:11: solid.plates[0].elements: value [0, 40]: element 0 out of range; allowed: numbers in [1, 1000]"},
        BadCase{"DegreeThree", edit("      elements: [4, 40]", "      elements: [4, 40]\n      degree: 3"), 
                "<string>:12: solid.plates[0].degree: value 3: out of range; allowed: integers in [1, 2]"},
        BadCase{"ClampedNamesNoEdge", edit("      elements: [4, 40]", "      elements: [4, 40]\n      clamped: [bottom, middle]"), 
                "<string>:12: solid.plates[0].clamped: value [bottom, middle]: 'middle' names no edge; allowed: any of left, right, bottom, top"},
        BadCase{"ClampedEmpty", edit("      elements: [4, 40]", "      elements: [4, 40]\n      clamped: []"), 
                "<string>:12: solid.plates[0].clamped: value []: at least one edge must be clamped; allowed: any of left, right, bottom, top"},
        BadCase{"BucklesUnderItsOwnWeight", edit("density: 2000", "density: 100000"), 
                "<string>:9: solid.plates[0].height: value 0.08: plate 'plate' buckles under its own weight: clamped at its base it stands up to 0.04037 m (1.986 (E' I / q)^(1/3), Greenhill); make it shorter, stiffer or lighter, or start it with initial.static: false"},
        BadCase{"TwoClampedEdgesNameNoTip", edit("      elements: [4, 40]", "      elements: [4, 40]\n      clamped: [bottom, top]"), 
                "<string>:12: solid.plates[0].clamped: value [bottom, top]: with two or more edges clamped the tip is ambiguous: name its edge with tip: left, right, bottom or top"},
        BadCase{"ReleaseOfASideTip", edit("      elements: [4, 40]", "      elements: [4, 40]\n      clamped: [left]\n      initial: {release_tip_deflection: 0.001}"), 
                "<string>:13: solid.plates[0].initial.release_tip_deflection: value 0.001: a release bends the tip along x, as on a top or bottom tip edge; this plate's tip is on a side edge"},
        BadCase{"TipOnAClampedEdge", edit("      elements: [4, 40]", "      elements: [4, 40]\n      tip: bottom"), 
                "<string>:12: solid.plates[0].tip: value bottom: edge 'bottom' is clamped: the tip is the middle of an edge that moves"},
        BadCase{"PlateOutsideTank", edit("[0.15, 0.0]", "[0.2995, 0.0]"), 
                "<string>:10: solid.plates[0].base_center: value [0.2995, 0.0]: plate [0.298, 0.301] x [0, 0.08] m does not fit in the tank [0, 0.3] x [0, 0.25] m"},
        BadCase{"PlateTooTall", edit("height: 0.08", "height: 0.3"), 
                "<string>:10: solid.plates[0].base_center: value [0.15, 0.0]: plate [0.1485, 0.1515] x [0, 0.3] m does not fit in the tank [0, 0.3] x [0, 0.25] m"},
        BadCase{"PlatesOverlap", std::string(kGood) + "    - name: second\n      thickness: 0.003\n      height: 0.05\n      base_center: [0.151, 0.02]\n      elements: [2, 20]\n", 
                "<string>:15: solid.plates[1].base_center: value [0.151, 0.02]: plate 'second' overlaps plate 'plate' ([0.1485, 0.1515] x [0, 0.08] m)"},
        BadCase{"DuplicateName", std::string(kGood) + "    - name: plate\n      thickness: 0.003\n      height: 0.05\n      base_center: [0.10, 0.0]\n      elements: [2, 20]\n", 
                "<string>:12: solid.plates[1].name: value plate: plate name 'plate' is used twice"},
        BadCase{"PoissonHalf", edit("poisson_ratio: 0.3", "poisson_ratio: 0.5"), 
                "<string>:3: solid.material.poisson_ratio: value 0.5: out of range; allowed: numbers in [0, 0.5)"},
        BadCase{"NegativeModulus", edit("youngs_modulus: 1.0e7", "youngs_modulus: -1.0e7"), 
                "<string>:3: solid.material.youngs_modulus: value -1.0e7: out of range; allowed: numbers in [1, 1e+13]"},
        BadCase{"ThetaBelowStability", edit("theta: 1.42", "theta: 1.2"), 
                "<string>:4: solid.integrator.theta: value 1.2: out of range; allowed: numbers in [1.37, 2]"},
        BadCase{"ThetaWithNewmark", edit("type: wilson_theta", "type: newmark"), 
                "<string>:4: solid.integrator.theta: unknown key 'theta'; allowed here: type"},
        BadCase{"UnknownIntegrator", edit("type: wilson_theta, theta: 1.42", "type: runge_kutta"), 
                "<string>:4: solid.integrator.type: value runge_kutta: not allowed; allowed: wilson_theta, newmark, generalized_alpha"},
        BadCase{"RatioAndCoefficients", edit("{ratio: 0.08}", "{ratio: 0.08, alpha: 1.0}"), 
                "<string>:5: solid.damping.alpha: value 1.0: give either ratio (with frequencies or frequency) or the coefficients alpha and beta, not both"},
        BadCase{"FrequenciesDescending", edit("{ratio: 0.08}", "{ratio: 0.08, frequencies: [35.0, 5.0]}"), 
                "<string>:5: solid.damping.frequencies: value [35.0, 5.0]: the second frequency must be larger than the first"},
        BadCase{"ProportionalToNothing", edit("{ratio: 0.08}", "{ratio: 0.08, frequency: 2.0, proportional_to: volume}"), 
                "<string>:5: solid.damping.proportional_to: value volume: not allowed; allowed: mass, stiffness"},
        BadCase{"NeoHookeanPlaneStress", edit("plane: strain\n  material: {model: saint_venant_kirchhoff", "plane: stress\n  material: {model: neo_hookean"), 
                "<string>:3: solid.material.model: value neo_hookean: neo_hookean is implemented for plane strain only; allowed with plane: stress: saint_venant_kirchhoff"},
        BadCase{"ThicknessNotANumber", edit("thickness: 0.003", "thickness: thin"), 
                "<string>:8: solid.plates[0].thickness: value thin: expected a number"},
        BadCase{"NoPlates", edit("  plates:\n    - name: plate\n      thickness: 0.003\n      height: 0.08\n      base_center: [0.15, 0.0]\n      elements: [4, 40]\n", "  plates: []\n"), 
                "<string>:6: solid.plates: value []: at least one plate is required"},
        BadCase{"MonitorOutsideThePlate", edit("      elements: [4, 40]", "      elements: [4, 40]\n      monitors: [{name: mid, at: [0.2, 0.04]}]"),
                "<string>:12: solid.plates[0].monitors[0].at: value [0.2, 0.04]: point outside plate 'plate' ([0.1485, 0.1515] x [0, 0.08] m, its reference shape)"},
        BadCase{"MonitorsNotAList", edit("      elements: [4, 40]", "      elements: [4, 40]\n      monitors: {name: mid, at: [0.15, 0.04]}"),
                "<string>:12: solid.plates[0].monitors: value {name: mid, at: [0.15, 0.04]}: must be a list of {name: <text>, at: [x, y]} (stress: true adds the von Mises stress)"},
        BadCase{"MonitorNameUsedOnTwoPlates", edit("      elements: [4, 40]", "      elements: [4, 40]\n      monitors: [{name: mid, at: [0.15, 0.04]}]") +
                    "    - name: second\n      thickness: 0.003\n      height: 0.05\n      base_center: [0.10, 0.0]\n      elements: [2, 20]\n      monitors: [{name: mid, at: [0.10, 0.02]}]\n",
                "<string>:18: solid.plates[1].monitors[0].name: value mid: monitor name 'mid' is used twice (monitor names are unique across plates)"},
        BadCase{"BothReleaseKinds", edit("      elements: [4, 40]", "      elements: [4, 40]\n      initial: {release_tip_load: [0.01, 0], release_tip_deflection: 0.002}"), 
                "<string>:12: solid.plates[0].initial.release_tip_deflection: value 0.002: give release_tip_load or release_tip_deflection, not both"}),
    [](const auto& info) { return std::string(info.param.label); });
