// Shared helpers of the fluid tests: scenes in code, a time-series recorder
// and the standalone time loop (the app's loop is not available without deal.II).
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "seiche/core/model.h"
#include "seiche/core/scene.h"
#include "seiche/fluid/fluid_model.h"
#include "test_sinks.h"

namespace seiche::fluid::ftest {

/// The paper's tank (0.30 x 0.25 m) with water 0.10 m deep at spacing dx.
inline FluidParams paper_tank(double dx) {
  FluidParams p;
  p.dx = dx;
  p.water = {{Vec2(0.0, 0.0), Vec2(0.30, 0.10)}};
  p.probes = {{"floor", Vec2(0.075, 0.0)}};
  return p;
}

inline SceneCommon paper_common() {
  SceneCommon c;
  c.tank.length = 0.30;
  c.tank.height = 0.25;
  return c;
}

/// Collects rows of time series in memory, with the time of each row.
class SeriesRecorder final : public seiche::testing::SeriesSink {
 public:
  std::vector<double> time;
  std::vector<std::pair<std::string, std::vector<double>>> as_list() const {
    return {data.begin(), data.end()};
  }
};

using seiche::testing::MetaRecorder;

/// Runs the model to t_end with the auto time step, recording every `every` seconds.
inline void run(Model& model, double t_end, SeriesRecorder& rec, double every = 0.005) {
  model.start();
  double t = 0.0, next = 0.0;
  while (t < t_end - 1e-12) {
    if (t >= next - 1e-12) {
      rec.time.push_back(t);
      model.record(rec);
      next += every;
    }
    const double dt = std::min(model.stable_dt(), t_end - t);
    model.step(t, dt);
    t += dt;
  }
  rec.time.push_back(t);
  model.record(rec);
}

}  // namespace seiche::fluid::ftest
