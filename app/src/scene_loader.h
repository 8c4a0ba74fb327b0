// Scene assembly: the top-level keys of the scene YAML, and the Model built
// from only the sections the scene names (a dry run builds no fluid, a
// sloshing run no solid).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "seiche/core/config.h"
#include "seiche/core/model.h"
#include "seiche/core/scene.h"

namespace seiche::app {

struct OutputSettings {
  double timeseries_interval = 0.0;  ///< s; 0 = every step
  double snapshot_interval = 0.05;   ///< s; 0 = no snapshots
  double flush_interval_s = 5.0;     ///< wall seconds between flushes
  double checkpoint_interval_s = 60.0;  ///< wall seconds between checkpoints; 0 = none
  bool plate_outlines = false;  ///< snapshots of each plate's outline with its nodal loads
};

struct Scene {
  ConfigNode root;
  SceneCommon common;
  OutputSettings output;
  bool has_excitation = false;
  std::string kind;  ///< "dry solid", "fluid", "coupled"
  std::shared_ptr<Model> model;
};

/// Reads and validates the whole scene, builds its model. Throws InputError
/// (nothing has been written yet).
Scene load_scene(const std::string& file, const std::vector<std::string>& overrides);

/// Version of the deal.II library linked into the solid module ("" if none).
std::string dealii_version();

}  // namespace seiche::app
