// The one time loop of seiche: dt selection, stepping, time series, field
// snapshots, progress on stderr, and the end-of-run analysis into /meta.
#pragma once

#include <string>

#include "scene.h"

namespace seiche::app {

struct RunOptions {
  std::string output_dir;
  bool quiet = false;
};

/// Runs the scene to its end time. Throws RunError on failure after flushing
/// everything recorded so far (and marking /meta status as failed).
void run_scene(Scene& scene, const RunOptions& options);

/// The dt the run would start with and whether it is fixed (for `check`).
double initial_dt(const Scene& scene, bool& fixed);

}  // namespace seiche::app
