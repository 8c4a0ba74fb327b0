// Speed against error of the deal.II plate (issue 2, "Speed against error").
//
// For each mesh (elements through the thickness x along the height, degree)
// and time step: free vibration of the paper's plate (plane strain, no
// gravity, undamped, released from a 2 mm static tip deflection) for 0.6 s;
// the mean period from the tip's upward zero crossings is compared with beam
// theory (1 / 5.613 Hz = 0.17816 s). The same element counts on a slender
// cantilever (L/t = 100) under a dead tip load P L^2/EI = 5 give the elastica
// tip error (w/L = 0.71379). Then the cost of one step of the paper's plate
// at dt = 1.6e-5 s over 1e5 steps of a 1 GPa plate, with its energy drift.
//
// Usage: bench_solid_plate [OUTPUT_DIR]   (writes OUTPUT_DIR/run.h5; default /tmp/bench_solid)
// Plot:  /usr/bin/python3 benchmarks/solid/plot_speed_error.py OUTPUT_DIR/run.h5 docs/solid_speed_error.png
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "seiche/core/analysis.h"
#include "seiche/core/output.h"
#include "seiche/solid/solid.h"
#include "../../tests/solid/plate_fixtures.h"  // the paper's plate, shared with the tests

using namespace seiche;
using namespace seiche::solid;

namespace {

SolidParams plate_params(int nx, int ny, int degree, double thickness) {
  SolidParams s = testing::paper_params(nx, ny, degree);
  s.plates[0].thickness = thickness;
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Row {
  int nx, ny, degree;
  double dt;
  std::size_t dofs;
  long steps;
  double wall, ms_per_step, cpu_ms_per_step, period, period_err, elastica_err;
};

double elastica_error(int nx, int ny, int degree) {
  SolidParams s = plate_params(nx, ny, degree, 0.0008);
  SceneCommon common;
  common.body_force.gravity = Vec2::Zero();
  PlateSystem plate(s, 0, common);
  const double nu = 0.3, e = 1e7 / (1 - nu * nu), ei = e * std::pow(0.0008, 3) / 12, L = 0.08;
  plate.set_tip_load(Vec2(5.0 * ei / (L * L), 0.0));
  plate.solve_static(0.0, Vec2::Zero(), 8);
  return plate.tip_displacement().x() / L / 0.71379 - 1.0;
}

Row run_case(int nx, int ny, int degree, double dt, double t_end) {
  SolidParams s = plate_params(nx, ny, degree, 0.003);
  s.plates[0].release_tip_deflection = 0.002;
  SceneCommon common;
  common.body_force.gravity = Vec2::Zero();
  PlateSystem plate(s, 0, common);
  plate.initialize();
  const long n = std::lround(t_end / dt);
  std::vector<double> t{0.0}, x{plate.tip_displacement().x()};
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  for (long i = 0; i < n; ++i) {
    plate.step(i * dt, dt);
    t.push_back((i + 1) * dt);
    x.push_back(plate.tip_displacement().x());
  }
  const double wall = seconds_since(t0);
  const auto f = analysis::dominant_frequency_crossings(t, x);
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  Row r{nx, ny, degree, dt, plate.n_dofs(), n, wall, 1e3 * wall / n, 1e3 * cpu / n, 0, 0, 0};
  r.period = f ? 1.0 / *f : NAN;
  r.period_err = r.period / (1.0 / 5.613) - 1.0;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "/tmp/bench_solid";
  struct Case { int nx, ny, degree; double dt; };
  std::vector<Case> cases = {
      {4, 40, 1, 2.5e-4}, {2, 20, 1, 2.5e-4}, {8, 80, 1, 2.5e-4}, {4, 160, 1, 2.5e-4}, {16, 160, 1, 2.5e-4},
      {1, 20, 2, 2.5e-4}, {2, 40, 2, 2.5e-4}, {2, 80, 2, 2.5e-4}, {4, 80, 2, 2.5e-4},
      {4, 40, 1, 1.6e-5}, {4, 40, 1, 1e-3}, {4, 40, 1, 5e-3},
      {2, 40, 2, 1.6e-5}, {2, 40, 2, 1e-3}, {2, 40, 2, 5e-3}};
  RunWriter writer(out, "benchmark: bench_solid_plate", 1e9);
  std::printf("| mesh | degree | dt (s) | dofs | steps | wall (s) | ms/step (wall) | ms/step (CPU) | period (s) | period error vs beam theory | elastica tip error (PL^2/EI = 5) |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  int k = 0;
  for (const Case& c : cases) {
    Row r = run_case(c.nx, c.ny, c.degree, c.dt, 0.6);
    r.elastica_err = elastica_error(c.nx, c.ny, c.degree);
    std::printf("| %d x %d | Q%d | %.2g | %zu | %ld | %.2f | %.3f | %.3f | %.5f | %+.2f %% | %+.2f %% |\n", c.nx, c.ny,
                c.degree, c.dt, r.dofs, r.steps, r.wall, r.ms_per_step, r.cpu_ms_per_step, r.period, 100 * r.period_err,
                100 * r.elastica_err);
    std::fflush(stdout);
    writer.begin_row(k++);
    writer.put("n_thickness", "1", c.nx);
    writer.put("n_height", "1", c.ny);
    writer.put("degree", "1", c.degree);
    writer.put("dt", "s", c.dt);
    writer.put("dofs", "1", static_cast<double>(r.dofs));
    writer.put("steps", "1", static_cast<double>(r.steps));
    writer.put("wall_time", "s", r.wall);
    writer.put("ms_per_step", "ms", r.ms_per_step);
    writer.put("cpu_ms_per_step", "ms", r.cpu_ms_per_step);
    writer.put("period", "s", r.period);
    writer.put("period_error", "1", r.period_err);
    writer.put("elastica_error", "1", r.elastica_err);
    writer.end_row();
  }

  // Hard case and per-step cost: 1 GPa paper plate, dt = 1.6e-5 s, 1e5 steps,
  // undamped (Newmark conserves energy; Wilson-theta dissipates high modes).
  for (IntegratorType type : {IntegratorType::wilson_theta, IntegratorType::newmark}) {
    SolidParams s = plate_params(4, 40, 1, 0.003);
    s.material.youngs_modulus = 1e9;
    s.integrator.type = type;
    s.plates[0].release_tip_deflection = 0.002;
    SceneCommon common;
    common.body_force.gravity = Vec2::Zero();
    PlateSystem plate(s, 0, common);
    plate.initialize();
    const double e0 = plate.strain_energy();
    const double dt = 1.6e-5;
    long iters = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    for (long i = 0; i < 100000; ++i) {
      plate.step(i * dt, dt);
      iters += plate.newton_iterations();
    }
    const double wall = seconds_since(t0);
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    const double e1 = plate.strain_energy() + plate.kinetic_energy();
    const char* name = type == IntegratorType::newmark ? "newmark" : "wilson_theta";
    std::printf("\n1 GPa paper plate (4 x 40 Q1, %zu dofs), %s, dt 1.6e-5 s, 1e5 steps: %.3f ms/step wall, %.3f ms/step CPU, "
                "%.2f Newton corrections/step, %d factorisations, energy change %+.4f %%\n",
                plate.n_dofs(), name, 1e3 * wall / 1e5, 1e3 * cpu / 1e5, iters / 1e5, plate.n_factorizations(),
                100 * (e1 / e0 - 1));
    writer.put(std::string("ms_per_step_1GPa_") + name, 1e3 * wall / 1e5, "ms");
    writer.put(std::string("cpu_ms_per_step_1GPa_") + name, 1e3 * cpu / 1e5, "ms");
    writer.put(std::string("energy_change_1GPa_") + name, e1 / e0 - 1, "1");
  }
  writer.flush();
  std::printf("\nwrote %s\n", writer.file_path().c_str());
  return 0;
}
