// Speed against error for the paper's tank: for dx = 3, 2, 1.5, 1 mm,
//   - hydrostatic floor pressure (probe at x = 0.075 m, mean over t = 0.4 .. 0.6 s) against 981 Pa
//     (rho0 g H) and against the weight of the water (total mass g / L, the
//     masses include the hydrostatic compression);
//   - first sloshing frequency (mode 1, A = 3 mm, alpha = 1 as in the paper,
//     3 s, four periods), measured as FluidModel::finish does
//     for a run (/meta/measured_sloshing_frequency: a damped sine fitted to
//     water_level_left; beside it the mean crossings of the gauge smoothed
//     over 50 ms and the spectral peak), the errors against Lamb's first
//     mode, sqrt(g k tanh(k H)) / 2 pi with
//     k = pi / L: 1.4253 Hz;
// with the wall time of each run. Prints a table and writes it to
// <out>/run.h5 (/timeseries/dx etc., one row per dx) for tools/plot_fluid_accuracy.py.
//
//   fluid_accuracy [--out DIR] [--dx 3,2,1.5,1] [--threads N] [--sloshing-seconds 3 (0: none)]
//                  [--gradient-correction none|kernel]
#include <chrono>
#include <cmath>
#include <map>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "seiche/core/analysis.h"
#include "seiche/core/output.h"
#include "seiche/fluid/fluid_model.h"

using namespace seiche;
using namespace seiche::fluid;

namespace {

struct Levels final : public TimeSeriesSink {
  std::vector<double> time, left, floor;
  void put(const std::string& name, const std::string&, double v) override {
    if (name == "water_level_left") left.push_back(v);
    if (name == "pressure_floor") floor.push_back(v);
  }
};

// Runs to t_end, recording every `every` s; returns wall seconds.
double run(FluidModel& m, double t_end, double every, Levels& rec) {
  const auto w0 = std::chrono::steady_clock::now();
  double t = 0.0, next = 0.0;
  while (t < t_end - 1e-12) {
    if (t >= next - 1e-12) {
      rec.time.push_back(t);
      m.record(rec);
      next += every;
    }
    const double dt = std::min(m.stable_dt(), t_end - t);
    m.step(t, dt);
    t += dt;
  }
  rec.time.push_back(t);
  m.record(rec);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
}

struct Meta final : public MetaSink {
  std::map<std::string, double> values;
  void put(const std::string& key, double value, const std::string&) override { values[key] = value; }
  void put_text(const std::string&, const std::string&) override {}
  double get(const std::string& key) const {
    auto it = values.find(key);
    return it == values.end() ? 0.0 : it->second;
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string out = "fluid_accuracy_out";
  std::vector<double> dxs{3.0, 2.0, 1.5, 1.0};
  int threads = 0;
  double t_slosh = 3.0;
  FluidParams::GradientCorrection correction = FluidParams{}.gradient_correction;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string key = argv[a];
    if (key == "--out") out = argv[a + 1];
    else if (key == "--threads") threads = std::atoi(argv[a + 1]);
    else if (key == "--sloshing-seconds") t_slosh = std::atof(argv[a + 1]);
    else if (key == "--gradient-correction") {
      const std::string v = argv[a + 1];
      if (v != "none" && v != "kernel") {
        std::fprintf(stderr, "--gradient-correction: none or kernel, not %s\n", v.c_str());
        return 2;
      }
      correction = v == "kernel" ? FluidParams::GradientCorrection::kernel : FluidParams::GradientCorrection::none;
    }
    else if (key == "--dx") {
      dxs.clear();
      std::stringstream ss(argv[a + 1]);
      std::string item;
      while (std::getline(ss, item, ',')) dxs.push_back(std::stod(item));
    } else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  SceneCommon common;
  common.tank.length = 0.30;
  common.tank.height = 0.25;
  RunWriter writer(out, "fluid_accuracy: paper tank, hydrostatic and free sloshing against dx\n");
  std::printf("gradient correction: %s\n", correction == FluidParams::GradientCorrection::kernel ? "kernel" : "none");
  // Lamb's first sloshing mode of the tank (k = pi / L).
  const double depth = 0.10;  // the still water, m
  const double g = std::abs(common.body_force.gravity.y()), k1 = M_PI / common.tank.length;
  const double f_lamb = std::sqrt(g * k1 * std::tanh(k1 * depth)) / (2.0 * M_PI);
  std::printf("Lamb's first mode: %.4f Hz\n", f_lamb);
  std::printf("| dx (mm) | particles | floor pressure (Pa) | error | against the weight | wall s (0.6 s) | f1 crossings (Hz) | error | f1 spectral peak (Hz) | f1 fit (Hz) | error | damping ratio, fit | wall s (%.1f s) |\n",
              t_slosh);
  std::printf("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (double dx_mm : dxs) {
    FluidParams p;
    p.dx = dx_mm * 1e-3;
    p.water = {{Vec2(0.0, 0.0), Vec2(common.tank.length, depth)}};
    p.probes = {{"floor", Vec2(0.075, 0.0)}};
    p.threads = threads;
    p.gradient_correction = correction;
    FluidModel still(p, common);
    Levels hs;
    const double wall_h = run(still, 0.6, 0.005, hs);
    const double p_floor = analysis::mean_over_window(hs.time, hs.floor, 0.4, 0.6);

    const double weight = still.total_mass() * std::abs(common.body_force.gravity.y()) / common.tank.length;

    double f = 0.0, f_dft = 0.0, f_fit = 0.0, zeta_fit = 0.0, wall_s = 0.0;
    if (t_slosh > 0.0) {
      p.perturbation_mode = 1;
      p.perturbation_amplitude = 0.003;
      FluidModel slosh(p, common);
      Levels sl;
      wall_s = run(slosh, t_slosh, 0.0025, sl);
      Meta meta;
      slosh.finish(meta, sl.time, {{"water_level_left", sl.left}});
      f = meta.get("measured_sloshing_frequency_crossings");
      f_dft = meta.get("measured_sloshing_frequency_dft");
      f_fit = meta.get("measured_sloshing_frequency");
      zeta_fit = meta.get("sloshing_damping_ratio");
    }

    const double ep = 100.0 * (p_floor / 981.0 - 1.0), ef = 100.0 * (f / f_lamb - 1.0);
    const double ef_fit = 100.0 * (f_fit / f_lamb - 1.0);
    const double ew = 100.0 * (p_floor / weight - 1.0);
    std::printf("| %.1f | %zu | %.1f | %+.2f %% | %+.2f %% | %.1f | %.4f | %+.2f %% | %.4f | %.4f | %+.2f %% | %.4f | %.1f |\n",
                dx_mm, still.n_particles(), p_floor, ep, ew, wall_h, f, ef, f_dft, f_fit, ef_fit, zeta_fit, wall_s);
    std::fflush(stdout);
    writer.begin_row(dx_mm * 1e-3);
    writer.put("dx", "m", dx_mm * 1e-3);
    writer.put("n_particles", "1", static_cast<double>(still.n_particles()));
    writer.put("floor_pressure", "Pa", p_floor);
    writer.put("floor_pressure_error", "%", ep);
    writer.put("floor_pressure_error_against_weight", "%", ew);
    writer.put("wall_seconds_hydrostatic", "s", wall_h);
    writer.put("sloshing_frequency", "Hz", f);
    writer.put("sloshing_frequency_error", "%", ef);
    writer.put("sloshing_frequency_dft", "Hz", f_dft);
    writer.put("sloshing_frequency_fit", "Hz", f_fit);
    writer.put("sloshing_frequency_fit_error", "%", ef_fit);
    writer.put("sloshing_damping_ratio_fit", "1", zeta_fit);
    writer.put("wall_seconds_sloshing", "s", wall_s);
    writer.put("sloshing_seconds", "s", t_slosh);
    writer.end_row();
    writer.flush();
  }
  return 0;
}
