// Speed of the WCSPH fluid in the paper's tank (0.30 x 0.25 m, water 0.10 m)
// at dx = 1.5 mm (13 400 particles) and at 4x and 16x as many particles
// (dx / 2, dx / 4), on 1 and 2 threads.
//
//   fluid_bench [--seconds S] [--scales 1,4,16] [--threads 1,2]
//   fluid_bench --energy T [--threads N]
//
// Each case: build, 20 warm-up steps, then steps at the auto dt until S wall
// seconds (default 4) have passed. Prints neighbour-search and force time per
// step, pair interactions per second, steps per second, wall seconds per
// simulated second and memory per particle.
//
// --energy T runs the scale-1 tank for T simulated seconds at a fixed
// dt = 3e-5 s (below its limit of 4.9e-5 s) and prints the kinetic and
// mechanical energy with 17 digits, to compare two builds of the force pass.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "seiche/fluid/fluid_model.h"

using namespace seiche;
using namespace seiche::fluid;

namespace {

std::vector<int> parse_list(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stoi(item));
  return out;
}

FluidParams bench_params(double dx, int threads) {
  FluidParams p;
  p.dx = dx;
  p.water = {{Vec2(0.0, 0.0), Vec2(0.30, 0.10)}};
  p.perturbation_mode = 1;  // a moving free surface, as in a sloshing run
  p.perturbation_amplitude = 0.005;
  p.threads = threads;
  return p;
}

int run_energy(const SceneCommon& common, double t_end, int threads) {
  FluidModel m(bench_params(0.0015, threads), common);
  const double dt = 3e-5;
  const auto w0 = std::chrono::steady_clock::now();
  const long n_steps = std::lround(t_end / dt);
  for (long k = 0; k < n_steps; ++k) m.step(k * dt, dt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  std::printf("particles %zu threads %d steps %ld t %.6f s\n", m.n_particles(), threads, n_steps, n_steps * dt);
  std::printf("kinetic_energy %.17g J/m\nmechanical_energy %.17g J/m\n", m.kinetic_energy(), m.mechanical_energy());
  std::printf("wall %.2f s (%.0f steps/s)\n", wall, n_steps / wall);
  return 0;
}

void usage(std::FILE* to) {
  std::fprintf(to,
               "usage: fluid_bench [--seconds S] [--scales 1,4,16] [--threads 1,2]\n"
               "       fluid_bench --energy T [--threads N]   (fixed dt 3e-5 s, prints energies)\n");
}

}  // namespace

int main(int argc, char** argv) {
  double budget = 4.0;
  double energy_end = 0.0;
  std::vector<int> scales{1, 4, 16}, threads{1, 2};
  for (int a = 1; a < argc; a += 2) {
    const std::string key = argv[a];
    if (key == "--help" || key == "-h") {
      usage(stdout);
      return 0;
    }
    if (a + 1 >= argc) {
      usage(stderr);
      return 2;
    }
    if (key == "--energy") energy_end = std::atof(argv[a + 1]);
    else if (key == "--seconds") budget = std::atof(argv[a + 1]);
    else if (key == "--scales") scales = parse_list(argv[a + 1]);
    else if (key == "--threads") threads = parse_list(argv[a + 1]);
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      usage(stderr);
      return 2;
    }
  }
  SceneCommon common;
  common.tank.length = 0.30;
  common.tank.height = 0.25;
  if (energy_end > 0.0) return run_energy(common, energy_end, threads.front());

  std::printf("# fluid_bench: paper tank, water 0.30 x 0.10 m, artificial viscosity, XSPH, mirror walls, double\n");
  std::printf("# hardware threads available: %d\n", omp_get_max_threads());
  std::printf("| particles | dx (mm) | threads | search ms/step | force ms/step | other ms/step | pairs/s (1e6) "
              "| steps/s | wall s per sim s | bytes/particle |\n");
  std::printf("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (int scale : scales) {
    const double dx = 0.0015 / std::sqrt(static_cast<double>(scale));
    for (int nt : threads) {
      FluidModel m(bench_params(dx, nt), common);
      double t = 0.0;
      for (int k = 0; k < 20; ++k) {
        const double dt = m.stable_dt();
        m.step(t, dt);
        t += dt;
      }
      const double s0 = m.search_seconds(), f0 = m.force_seconds();
      const double t_sim0 = t;
      const auto w0 = std::chrono::steady_clock::now();
      int steps = 0;
      double wall = 0.0;
      while (wall < budget || steps < 10) {
        const double dt = m.stable_dt();
        m.step(t, dt);
        t += dt;
        ++steps;
        wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      }
      const double search = (m.search_seconds() - s0) / steps, force = (m.force_seconds() - f0) / steps;
      const double pairs = static_cast<double>(m.n_pair_interactions());
      std::printf("| %zu | %.3f | %d | %.3f | %.3f | %.3f | %.1f | %.0f | %.1f | %.0f |\n", m.n_particles(), dx * 1e3,
                  nt, 1e3 * search, 1e3 * force, 1e3 * (wall / steps - search - force), pairs / force * 1e-6,
                  steps / wall, wall / (t - t_sim0), m.bytes_per_particle());
      std::fflush(stdout);
    }
  }
  return 0;
}
