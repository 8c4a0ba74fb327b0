// Reading the `fluid:` section: defaults, and bad sections with the exact message.
#include <gtest/gtest.h>

#include "fluid_test_util.h"
#include "seiche/core/config.h"
#include "seiche/core/errors.h"

using namespace seiche;
using namespace seiche::fluid;

namespace {

std::string error_of(const std::string& yaml, double dt = 0.0) {
  try {
    const ConfigNode root = ConfigNode::load_string(yaml, {}, "scene.yaml");
    SceneCommon c = ftest::paper_common();
    c.dt = dt;
    build_fluid(root.child("fluid"), c);
    root.check_no_unknown_keys();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(FluidConfig, DefaultsOfThePaper) {
  const ConfigNode root = ConfigNode::load_string("fluid:\n  dx: 0.005\n  water: {depth: 0.1}\n", {}, "scene.yaml");
  const FluidParams p = read_fluid_params(root.child("fluid"), ftest::paper_common());
  root.check_no_unknown_keys();
  EXPECT_EQ(p.density, 1000.0);
  EXPECT_EQ(p.smoothing_ratio, 1.33);
  EXPECT_EQ(p.kernel, KernelType::cubic_spline);
  EXPECT_EQ(p.sound_speed, 0.0);  // auto
  EXPECT_EQ(p.viscosity.alpha, 1.0);
  EXPECT_EQ(p.viscosity.beta, 0.2);
  EXPECT_EQ(p.viscosity.eta2, 0.001);
  EXPECT_EQ(p.xsph, 0.005);
  EXPECT_EQ(p.delta, 0.0);
  ASSERT_EQ(p.water.size(), 1u);
  EXPECT_EQ(p.water[0].hi, Vec2(0.30, 0.1));
  ASSERT_EQ(p.gauges.size(), 2u);
  EXPECT_EQ(p.gauges[1].point.x(), 0.30);
}

// Wendland C2's default h / dx is its own, 1.5; a given one is kept.
TEST(FluidConfig, WendlandKernelHasItsOwnSmoothingRatio) {
  const ConfigNode root =
      ConfigNode::load_string("fluid:\n  dx: 0.005\n  kernel: wendland_c2\n  water: {depth: 0.1}\n", {}, "scene.yaml");
  const FluidParams p = read_fluid_params(root.child("fluid"), ftest::paper_common());
  EXPECT_EQ(p.kernel, KernelType::wendland_c2);
  EXPECT_EQ(p.smoothing_ratio, 1.5);
  const ConfigNode given = ConfigNode::load_string(
      "fluid:\n  dx: 0.005\n  kernel: wendland_c2\n  smoothing_ratio: 1.7\n  water: {depth: 0.1}\n", {}, "scene.yaml");
  EXPECT_EQ(read_fluid_params(given.child("fluid"), ftest::paper_common()).smoothing_ratio, 1.7);
}

TEST(FluidConfig, FullSection) {
  const ConfigNode root = ConfigNode::load_string(R"(
fluid:
  dx: 0.004
  sound_speed: 15
  viscosity: {model: laminar, nu: 1.0e-6}
  density_diffusion: {delta: 0.1}
  shepard_every: 30
  water:
    - {lo: [0, 0], hi: [0.1, 0.2]}
  gauges: [{name: mid, x: 0.15}]
  probes: [{name: floor, at: [0.05, 0.0]}]
  threads: 1
)", {}, "scene.yaml");
  auto m = build_fluid(root.child("fluid"), ftest::paper_common());
  root.check_no_unknown_keys();
  EXPECT_EQ(m->c0(), 15.0);
  EXPECT_EQ(m->n_particles(), 25u * 50u);
  EXPECT_EQ(m->params().viscosity.model, ViscosityParams::Model::laminar);
  EXPECT_EQ(m->params().gauges.size(), 3u);
}

TEST(FluidConfig, RejectsBadSections) {
  EXPECT_EQ(error_of("fluid:\n  dx: -0.001\n  water: {depth: 0.1}\n"),
            "scene.yaml:2: fluid.dx: value -0.001: out of range; allowed: numbers in (0, 0.0625]");
  EXPECT_EQ(error_of("fluid:\n  dx: 0.002\n  water:\n    - {lo: [0, 0], hi: [0.4, 0.1]}\n"),
            "scene.yaml:4: fluid.water[0].hi: value [0.4, 0.1]: water outside the tank: hi must be <= [0.3, 0.25] "
            "(tank length, height)");
  EXPECT_EQ(error_of("fluid:\n  dx: 0.02\n  water:\n    - {lo: [0, 0], hi: [0.03, 0.1]}\n"),
            "scene.yaml:4: fluid.water[0].hi: value [0.03, 0.1]: dx = 0.02 m is too large for this water block of "
            "0.03 x 0.1 m: it needs at least 2 dx per side");
  EXPECT_EQ(error_of("fluid:\n  dx: 0.002\n  water: {depth: 0.1}\n  viscosity: {model: artificial, nu: 1e-6}\n"),
            error_of("fluid:\n  dx: 0.002\n  water: {depth: 0.1}\n  viscosity: {model: artificial, nu: 1e-6}\n"));
  const std::string unknown =
      error_of("fluid:\n  dx: 0.002\n  water: {depth: 0.1}\n  viscosity: {model: artificial, nu: 1e-6}\n");
  EXPECT_NE(unknown.find("fluid.viscosity.nu"), std::string::npos) << unknown;
  EXPECT_EQ(error_of("fluid:\n  dx: 0.002\n  sound_speed: fast\n  water: {depth: 0.1}\n"),
            "scene.yaml:3: fluid.sound_speed: value fast: allowed: auto or a number in (0, inf) (m/s)");
  EXPECT_EQ(error_of("fluid:\n  dx: 0.002\n  water: {depth: 0.1}\n  gauges: [{name: left, x: 0.1}]\n"),
            "scene.yaml:4: fluid.gauges[0].name: value left: gauge name already used (left and right are the wall "
            "gauges)");
  EXPECT_EQ(error_of("fluid:\n  dx: 0.002\n  water: {depth: 0.1}\n  probes: [{name: p, at: [0.1, 0.3]}]\n"),
            "scene.yaml:4: fluid.probes[0].at: value [0.1, 0.3]: probe outside the tank [0, 0.3] x [0, 0.25]");
  EXPECT_EQ(error_of("fluid:\n  dx: 0.002\n  water: {depth: 0.3}\n"),
            "scene.yaml:3: fluid.water.depth: value 0.3: out of range; allowed: numbers in (0, 0.25]");
  const std::string slip =
      error_of("fluid:\n  dx: 0.002\n  water: {depth: 0.1}\n  walls: no_slip\n  structure_boundary: mirror\n");
  EXPECT_NE(slip.find("fluid.walls: value no_slip: no_slip needs structure_boundary: ghost"), std::string::npos)
      << slip;
  const std::string walls = error_of("fluid:\n  dx: 0.002\n  water: {depth: 0.1}\n  walls: sticky\n");
  EXPECT_NE(walls.find("fluid.walls: value sticky"), std::string::npos) << walls;
  const std::string grad = error_of("fluid:\n  dx: 0.002\n  water: {depth: 0.1}\n  gradient_correction: yes\n");
  EXPECT_NE(grad.find("fluid.gradient_correction: value yes"), std::string::npos) << grad;
  const std::string surf = error_of("fluid:\n  dx: 0.002\n  water: {depth: 0.1}\n  free_surface: clamp\n");
  EXPECT_NE(surf.find("fluid.free_surface: value clamp"), std::string::npos) << surf;
  const std::string kernel = error_of("fluid:\n  dx: 0.002\n  water: {depth: 0.1}\n  kernel: gaussian\n");
  EXPECT_NE(kernel.find("fluid.kernel: value gaussian: not allowed; allowed: cubic_spline, wendland_c2"), std::string::npos)
      << kernel;
  const std::string shift = error_of("fluid:\n  dx: 0.002\n  water: {depth: 0.1}\n  shifting: yes\n");
  EXPECT_NE(shift.find("fluid.shifting: value yes"), std::string::npos) << shift;
  const std::string settle = error_of(
      "fluid:\n  dx: 0.002\n  water: {depth: 0.1}\n  settle_time: 0.2\n  perturbation: {mode: 1, amplitude: 0.003}\n");
  EXPECT_NE(settle.find("fluid.settle_time: value 0.2: cannot be combined with a perturbation"), std::string::npos)
      << settle;
  // The fluid does not judge a fixed time.dt: the runner checks it against
  // the whole scene's stable step, with the line it was given on
  // (BadScene.fluid_dt_above_the_stable_step).
  EXPECT_EQ(error_of("fluid:\n  dx: 0.003\n  water: {depth: 0.1}\n", 1e-3), "(no error)");
}

TEST(FluidConfig, ProjectScenesBuild) {
  // The fluid sections of the shipped scenes are valid (the app checks the rest).
  for (const char* name : {"hydrostatic", "sloshing_free", "sloshing_sine", "dam_break"}) {
    const ConfigNode root = ConfigNode::load_file(std::string(SEICHE_SOURCE_DIR) + "/configs/" + name + ".yaml");
    SceneCommon c = ftest::paper_common();
    auto m = build_fluid(root.child("fluid"), c);
    EXPECT_GT(m->n_particles(), 1000u) << name;
  }
}
