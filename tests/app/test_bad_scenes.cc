// Bad scenes: each gives exactly one clear error (file, line, YAML path,
// value, what is allowed), exit code 2, and nothing is written.
#include <gtest/gtest.h>

#include "cli_harness.h"

using namespace seiche_test;

namespace {

// A valid dry scene; each case replaces one line or adds one.
const std::string kBase =
    "name: bad_scene_base\n"                    // 1
    "time: {end: 0.01, dt: 1.0e-4}\n"          // 2
    "tank: {length: 0.30, height: 0.25}\n"     // 3
    "output: {snapshot_interval: 0}\n"         // 4
    "solid:\n"                                 // 5
    "  material: {youngs_modulus: 1.0e7, poisson_ratio: 0.3, density: 2000}\n"  // 6
    "  plates:\n"                              // 7
    "    - name: plate\n"                      // 8
    "      thickness: 0.003\n"                 // 9
    "      height: 0.08\n"                     // 10
    "      base_center: [0.15, 0.0]\n"         // 11
    "      elements: [4, 40]\n"                // 12
    "      clamped: [bottom]\n";               // 13

std::string replace(const std::string& text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  std::string s = text;
  s.replace(pos, from.size(), to);
  return s;
}

struct Case {
  const char* label;
  std::string scene;
  std::string set;       // extra --set arguments
  std::string expected;  // the whole stderr, after "seiche: error: <file>"
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.label; }

}  // namespace

class BadScene : public ::testing::TestWithParam<Case> {};

TEST_P(BadScene, IsRejectedWithItsExactMessageAndWritesNothing) {
  const Case& c = GetParam();
  const auto dir = scratch(std::string("bad_") + c.label);
  const std::string file = write_scene(dir, "scene.yaml", c.scene);
  const auto out = dir / "out";
  const auto r = run_seiche("run '" + file + "' --output '" + out.string() + "' " + c.set, dir);
  EXPECT_EQ(r.code, 2) << r.err;
  std::string err = r.err;
  const auto pos = err.find(file);
  if (pos != std::string::npos) err.replace(pos, file.size(), "scene.yaml");
  EXPECT_EQ(err, "seiche: error: " + c.expected + "\n");
  EXPECT_FALSE(std::filesystem::exists(out)) << "a rejected scene must write nothing";
}

INSTANTIATE_TEST_SUITE_P(
    App, BadScene,
    ::testing::Values(
        Case{"unknown_top_key", kBase + "tnak: {length: 1}\n", "",
             "scene.yaml:14: tnak: unknown key 'tnak'; allowed here: coupling, excitation, fluid, gravity, name, "
             "output, solid, tank, time"},
        // The keys are checked before the model is built: a typo beside a
        // plate of 50 000 elements (a long build) is named at once (issue
        // 13, item 11).
        Case{"unknown_key_beside_a_huge_mesh",
             replace(kBase, "      elements: [4, 40]\n", "      elements: [100, 500]\n") + "tnak: 1\n", "",
             "scene.yaml:14: tnak: unknown key 'tnak'; allowed here: coupling, excitation, fluid, gravity, name, "
             "output, solid, tank, time"},
        Case{"unknown_nested_key", replace(kBase, "      height: 0.08\n", "      height: 0.08\n      hieght: 0.1\n"),
             "", "scene.yaml:11: solid.plates[0].hieght: unknown key 'hieght'; allowed here: base_center, clamped, "
                 "degree, elements, height, initial, monitors, name, thickness, tip, tip_load, tractions"},
        Case{"missing_name", replace(kBase, "name: bad_scene_base\n", ""), "",
             "scene.yaml:1: <root>: missing required key 'name' (a text)"},
        Case{"negative_end", replace(kBase, "end: 0.01", "end: -1"), "",
             "scene.yaml:2: time.end: value -1: out of range; allowed: numbers in (0, inf)"},
        Case{"text_for_number", replace(kBase, "length: 0.30", "length: wide"), "",
             "scene.yaml:3: tank.length: value wide: expected a number"},
        Case{"zero_elements", replace(kBase, "elements: [4, 40]", "elements: [0, 40]"), "",
             "scene.yaml:12: solid.plates[0].elements: value [0, 40]: element 0 out of range; allowed: numbers in "
             "[1, 1000]"},
        Case{"plate_outside_tank", replace(kBase, "base_center: [0.15, 0.0]", "base_center: [0.299, 0.0]"), "",
             "scene.yaml:11: solid.plates[0].base_center: value [0.299, 0.0]: plate [0.2975, 0.3005] x [0, 0.08] m "
             "does not fit in the tank [0, 0.3] x [0, 0.25] m"},
        Case{"clamped_names_no_edge", replace(kBase, "clamped: [bottom]", "clamped: [bottm]"), "",
             "scene.yaml:13: solid.plates[0].clamped: value [bottm]: 'bottm' names no edge; allowed: any of left, "
             "right, bottom, top"},
        Case{"poisson_out_of_range", replace(kBase, "poisson_ratio: 0.3", "poisson_ratio: 0.5"), "",
             "scene.yaml:6: solid.material.poisson_ratio: value 0.5: out of range; allowed: numbers in [0, 0.5)"},
        Case{"unknown_excitation", kBase + "excitation: {type: earthquake}\n", "",
             "scene.yaml:14: excitation.type: value earthquake: not allowed; allowed: none, sine, pulse_a, pulse_b, "
             "pulse_c, record, table"},
        Case{"coupling_without_fluid", kBase + "coupling: {}\n", "",
             "scene.yaml:14: coupling: value {}: a coupling section needs both a solid and a fluid section"},
        Case{"bend_in_without_settling",
             kBase + "fluid: {dx: 0.005, threads: 1, water: {depth: 0.05}}\ncoupling: {bend_in: true}\n", "",
             "scene.yaml:15: coupling.bend_in: value true: the structures bend in while the water settles: give "
             "fluid.settle_time > 0"},
        // With bend_in the lattice is cut to the upright plate; a wall is
        // checked against the shape the plate bends into too.
        Case{"wall_in_the_way_of_a_bend_in",
             kBase + "      initial: {static: true, release_tip_deflection: 0.01}\n"
                     "fluid: {dx: 0.005, threads: 1, water: {depth: 0.05}, settle_time: 0.01}\n"
                     "coupling: {bend_in: true, rigid_walls: [{name: w, shape: rectangle, corner: [0.156, 0.07], "
                     "size: [0.01, 0.005]}]}\n",
             "", "scene.yaml:16: coupling.rigid_walls[0]: rigid wall 'w' overlaps plate 0 (solid.plates[0])"},
        Case{"set_out_of_range", kBase, "--set solid.plates[0].degree=3",
             "--set: solid.plates[0].degree: value 3: out of range; allowed: integers in [1, 2]"},
        // Sizes the machine cannot hold are refused before anything is made
        // (issue 13, item 10); --max-memory sets the limit.
        Case{"plate_too_large_for_memory", kBase, "--set solid.plates[0].elements=[1000,1000] --max-memory 16",
             "--set: solid.plates[0].elements: value [1000, 1000]: a plate of 2.004e+06 dofs needs an estimated "
             "546 GB, above the limit of 16 GB (--max-memory; raise it with --max-memory GB)"},
        Case{"too_many_steps", kBase, "--set time.end=1e300",
             "--set: time.end: value 1e300: needs 1e+304 steps of 0.0001 s; at most 1e+12 are allowed"},
        Case{"max_memory_not_a_number", kBase, "--max-memory lots",
             "--max-memory: 'lots' must be a positive number of GB"},
        // Errors in what --set adds point to --set, not to the file (issue
        // 13, item 15).
        Case{"dt_above_the_stable_step", replace(kBase, "dt: 1.0e-4", "dt: 1.0"), "",
             "scene.yaml:2: time.dt: value 1.0: exceeds the stable time step 0.00088307 s of this scene; allowed: "
             "(0, 0.00088307], or 0 for automatic"},
        Case{"set_dt_above_the_stable_step", kBase, "--set time.dt=2",
             "--set: time.dt: value 2: exceeds the stable time step 0.00088307 s of this scene; allowed: "
             "(0, 0.00088307], or 0 for automatic"},
        // A water's step limit too: the runner checks time.dt against the
        // whole scene's, where the line is known.
        Case{"fluid_dt_above_the_stable_step",
             "name: fluid_dt\ntime: {end: 0.01, dt: 1.0e-3}\ntank: {length: 0.30, height: 0.25}\n"
             "fluid: {dx: 0.005, threads: 1, water: {depth: 0.05}}\n",
             "", "scene.yaml:2: time.dt: value 1.0e-3: exceeds the stable time step 0.000230919 s of this scene; allowed: "
                 "(0, 0.000230919], or 0 for automatic"},
        Case{"set_plate_not_a_section", kBase, "--set solid.plates[0]=5",
             "--set: solid.plates[0]: expected a section of keys, got 5"},
        Case{"set_unknown_section", kBase, "--set frobnicate.x=1",
             "--set: frobnicate: unknown key 'frobnicate'; allowed here: coupling, excitation, fluid, gravity, name, "
             "output, solid, tank, time"},
        Case{"set_empty_key", kBase, "--set a..b=1", "--set a..b=1: an empty key in the path 'a..b'"},
        Case{"set_malformed", kBase, "--set time.end",
             "--set time.end: expected key.path=value"},
        Case{"gravity_wrong_size", kBase + "gravity: [0]\n", "",
             "scene.yaml:14: gravity: value [0]: expected a list of 2 numbers in [-981, 981]"},
        Case{"duplicate_key", replace(kBase, "      height: 0.08\n", "      height: 0.08\n      height: 0.3\n"), "",
             "scene.yaml:11: solid.plates[0].height: key given twice (first at line 10); give it once"},
        Case{"duplicate_section", kBase + "time: {end: 1.0}\n", "",
             "scene.yaml:14: time: key given twice (first at line 2); give it once"},
        Case{"second_document", kBase + "---\nname: other\n", "",
             "scene.yaml:15: a second YAML document ('---'); a scene file holds one"},
        Case{"section_as_list", replace(kBase, "  material: {youngs_modulus: 1.0e7, poisson_ratio: 0.3, density: 2000}\n",
                                        "  material: {youngs_modulus: 1.0e7, poisson_ratio: 0.3, density: 2000}\n"
                                        "  integrator: [newmark]\n"),
             "", "scene.yaml:7: solid.integrator: expected a section of key: value pairs, got a list; keys here: theta, type"},
        Case{"empty_section", kBase + "excitation:\n", "",
             "scene.yaml:14: excitation: empty value; give a value or a section, or remove the key"},
        Case{"set_empty_value", kBase, "--set time.end=",
             "--set time.end=: empty value; give a value (a default is restored by leaving the --set out)"},
        Case{"set_huge_index", kBase, "--set solid.plates[99999999999].thickness=1",
             "malformed key path 'solid.plates[99999999999].thickness': index 99999999999 is larger than any list in "
             "a scene"},
        Case{"modulus_too_large", replace(kBase, "youngs_modulus: 1.0e7", "youngs_modulus: 1.0e308"), "",
             "scene.yaml:6: solid.material.youngs_modulus: value 1.0e308: out of range; allowed: numbers in [1, 1e+13]"},
        // Issue 13's other triggers of items 8, 9, 10, 12 and 14.
        Case{"material_as_list",
             replace(kBase, "  material: {youngs_modulus: 1.0e7, poisson_ratio: 0.3, density: 2000}\n",
                     "  material: [rubber, 5.0e6]\n"),
             "", "scene.yaml:6: solid.material: expected a section of key: value pairs, got a list; keys here: "
                 "density, model, poisson_ratio, youngs_modulus"},
        Case{"damping_as_list",
             replace(kBase, "  plates:\n", "  damping: [0.5]\n  plates:\n"), "",
             "scene.yaml:7: solid.damping: expected a section of key: value pairs, got a list; keys here: alpha, "
             "beta, ratio"},
        Case{"output_as_list", replace(kBase, "output: {snapshot_interval: 0}", "output: [1, 2]"), "",
             "scene.yaml:4: output: expected a section of key: value pairs, got a list; keys here: "
             "checkpoint_interval, flush_interval, flush_interval_s, plate_outlines, snapshot_interval, "
             "timeseries_interval"},
        Case{"empty_fluid_section", kBase + "fluid:\n", "",
             "scene.yaml:14: fluid: empty value; give a value or a section, or remove the key"},
        Case{"set_fluid_dx_empty", kBase + "fluid: {dx: 0.006, water: {depth: 0.10}}\n", "--set fluid.dx=",
             "--set fluid.dx=: empty value; give a value (a default is restored by leaving the --set out)"},
        Case{"fluid_dx_too_fine_for_memory", kBase + "fluid: {dx: 1.0e-5, water: {depth: 0.10}}\n",
             "--max-memory 16",
             "scene.yaml:14: fluid.dx: value 1.0e-5: about 3e+08 particles need an estimated 300 GB, above the "
             "limit of 16 GB (--max-memory; raise it with --max-memory GB)"},
        Case{"fluid_dx_beyond_any_index", kBase + "fluid: {dx: 1.0e-20, water: {depth: 0.10}}\n", "",
             "scene.yaml:14: fluid.dx: value 1.0e-20: about 3e+38 particles; at most 2e9 can be indexed"},
        Case{"fluid_dx_infinitely_fine", kBase + "fluid: {dx: 1.0e-300, water: {depth: 0.10}}\n", "",
             "scene.yaml:14: fluid.dx: value 1.0e-300: about inf particles; at most 2e9 can be indexed"},
        Case{"thickness_vanishing", replace(kBase, "thickness: 0.003", "thickness: 1.0e-300"), "",
             "scene.yaml:9: solid.plates[0].thickness: value 1.0e-300: out of range; allowed: numbers in [1e-06, "
             "1000]"},
        Case{"gravity_huge",
             replace(kBase, "tank: {length: 0.30, height: 0.25}\n",
                     "tank: {length: 0.30, height: 0.25}\ngravity: [0, -1.0e300]\n"),
             "", "scene.yaml:4: gravity: value [0, -1.0e300]: element 1 out of range; allowed: numbers in [-981, 981]"},
        Case{"not_yaml", replace(kBase, "tank: {length: 0.30, height: 0.25}", "tank: {length: 0.30, height: 0.25"),
             "", "scene.yaml:4: not valid YAML: end of map flow not found"}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.label); });
