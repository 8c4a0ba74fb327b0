#include "scene_loader.h"

#include <cstdio>
#include <filesystem>

#include "seiche/core/errors.h"
#include "seiche/core/excitation.h"
#include "coupled_builder.h"
#include "seiche/coupler/coupled_model.h"
#include "seiche/fluid/fluid_model.h"
#include "seiche/fluid/params.h"
#include "solid_solvers.h"

namespace seiche::app {

namespace {

SceneCommon read_common(const ConfigNode& root, const std::string& file) {
  SceneCommon c;
  c.name = root.text("name");
  c.scene_dir = std::filesystem::path(file).parent_path().string();
  if (c.scene_dir.empty()) c.scene_dir = ".";
  const ConfigNode time = root.child("time");
  c.t_end = time.number("end", Range::positive());
  c.dt = time.number("dt", 0.0, Range::non_negative());
  c.dt_safety = time.number("dt_factor", 1.0, Range::left_open(0.0, 1.0));
  // Up to 100 g in each direction: far beyond any tank, and it keeps the
  // sound speed (10 sqrt(g H)) and the time step finite.
  c.body_force.gravity = root.vec2("gravity", Vec2(0.0, -9.81), Range::closed(-981.0, 981.0));
  const ConfigNode tank = root.child("tank");
  c.tank.length = tank.number("length", Range::positive());
  c.tank.height = tank.number("height", Range::positive());
  return c;
}

OutputSettings read_output(const ConfigNode& root, double t_end) {
  OutputSettings o;
  if (auto out = root.optional_child("output")) {
    o.timeseries_interval = out->number("timeseries_interval", 0.0, Range::closed(0.0, t_end));
    o.snapshot_interval = out->number("snapshot_interval", 0.05, Range::non_negative());
    // `flush_interval_s` is the key's old name (configs/README.md, "Units"):
    // read, with a warning, until version 0.2.
    if (out->has("flush_interval_s")) {
      if (out->has("flush_interval"))
        out->fail("flush_interval_s", "give flush_interval only (flush_interval_s is its old name)");
      o.flush_interval_s = out->number("flush_interval_s", Range::positive());
      std::fprintf(stderr, "seiche: warning: output.flush_interval_s is now output.flush_interval; the old name is "
                           "read until version 0.2\n");
    } else {
      o.flush_interval_s = out->number("flush_interval", 5.0, Range::positive());
    }
    o.checkpoint_interval_s = out->number("checkpoint_interval", o.checkpoint_interval_s, Range::non_negative());
    o.plate_outlines = out->boolean("plate_outlines", false);
  }
  return o;
}

}  // namespace

Scene load_scene(const std::string& file, const std::vector<std::string>& overrides) {
  Scene s{ConfigNode::load_file(file, overrides), {}, {}, false, "", nullptr};
  const ConfigNode& root = s.root;
  s.common = read_common(root, file);
  s.output = read_output(root, s.common.t_end);
  if (auto ex = root.optional_child("excitation")) {
    s.common.body_force.excitation = make_excitation(*ex, s.common.scene_dir);
    s.has_excitation = true;
  }
  const auto solid = root.optional_child("solid");
  const auto fluid = root.optional_child("fluid");
  const auto coupling = root.optional_child("coupling");
  // Every key is read, and every value checked, before anything is built:
  // a typo beside a mesh that takes minutes to build is named at once.
  if (solid) solid_solver(*solid).check(*solid, s.common);
  if (fluid) (void)fluid::read_fluid_params(*fluid, s.common, {});
  if (coupling && fluid) (void)coupling::CouplingParams::read(*coupling, s.common.tank);
  root.check_no_unknown_keys();
  if (solid && !fluid) {
    if (coupling) root.fail("coupling", "a coupling section needs both a solid and a fluid section");
    s.kind = "dry solid";
    const SolidSolver& solver = solid_solver(*solid);
    if (!solver.dry) solid->fail("solver", "'" + solid_solver_name(*solid) + "' runs only coupled to a fluid section");
    s.model = solver.dry(*solid, s.common);
  } else if (fluid && !solid) {
    if (coupling) {
      s.kind = "coupled (fluid and rigid structures)";
      s.model = build_coupled(nullptr, &*fluid, &*coupling, s.common, s.output.plate_outlines);
    } else {
      s.kind = "fluid";
      s.model = fluid::build_fluid(*fluid, s.common);
    }
  } else if (fluid && solid) {
    s.kind = "coupled";
    s.model = build_coupled(&*solid, &*fluid, coupling ? &*coupling : nullptr, s.common, s.output.plate_outlines);
  } else {
    root.fail("the scene needs a solid section, a fluid section or both");
  }
  root.check_no_unknown_keys();
  return s;
}

std::string dealii_version() { return SEICHE_DEALII_VERSION; }

}  // namespace seiche::app
