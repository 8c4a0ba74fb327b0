// Validation with the real SPH water (fluid_sph) and a rigid plate
// (RigidWall), no deal.II: a plate taller than the water splits the paper's
// tank into levels of 0.10 m and 0.06 m (issue 4, "two compartments", in the
// limit of an infinitely stiff plate). The coupler's barriers must stop the
// pressure leaking through the 3 mm plate, which is thinner than the kernel
// support, and the water's load on the plate (its mirror images and contact)
// must be the hydrostatic load:
//   F_x = rho g (h_left^2 - h_right^2) / 2 = 31.39 N/m.
// Coarse resolution for the test budget: dx = 6 mm (about 650 particles),
// 1 s of simulated time on one fluid thread: 6.7 s wall (3.1 s CPU) measured
// on the 2-core machine at load 10. (With 2 OpenMP threads on that loaded
// machine it took 2.5-7 min: the threads spin waiting for each other.)
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "test_sinks.h"
#include "seiche/core/geometry.h"
#include "seiche/coupler/coupled_model.h"
#include "seiche/fluid/fluid_model.h"

using namespace seiche;
using namespace seiche::coupling;

TEST(RigidPlateValidation, TwoCompartmentsHoldTheirLevels) {
  SceneCommon common;
  common.tank.length = 0.30;
  common.tank.height = 0.25;
  const double x_plate = 0.1485, w = 0.003, h_plate = 0.15;
  const double h_left = 0.10, h_right = 0.06;
  RigidWallParams plate;
  plate.name = "plate";
  plate.vertices = RigidWall::rectangle(Vec2(x_plate, 0.0), Vec2(w, h_plate));
  plate.edge_length = 0.006;
  fluid::FluidParams p;
  p.dx = 0.006;
  p.water = {{Vec2(0.0, 0.0), Vec2(x_plate, h_left)}, {Vec2(x_plate + w, 0.0), Vec2(0.30, h_right)}};
  p.threads = 1;  // no OpenMP spin-waiting when ctest runs tests side by side
  p.delta = 0.1;  // delta-SPH keeps the coarse pressure field smooth
  auto water = std::make_shared<fluid::FluidModel>(p, common, std::vector<std::vector<Vec2>>{plate.vertices});
  CouplingParams params;
  params.rigid_walls = {plate};
  CoupledModel model({water, water}, {}, params, common.body_force);

  auto count_left = [&] {
    int n = 0;
    for (const Vec2& x : water->positions()) n += x.x() < x_plate + 0.5 * w;
    return n;
  };
  const int n_left0 = count_left();
  const std::size_t n0 = water->n_particles();
  ASSERT_GT(n_left0, 400);
  const double t_end = std::getenv("SEICHE_T_END") ? std::atof(std::getenv("SEICHE_T_END")) : 1.0;
  double t = 0.0, fx_sum = 0.0, left_sum = 0.0, right_sum = 0.0;
  double diff_early = 0.0, diff_late = 0.0;
  int n_early = 0, n_late = 0;
  int n_avg = 0;
  int n_steps = 0;
  while (t < t_end) {
    const double dt = model.stable_dt();
    model.step(t, dt);
    t += dt;
    ++n_steps;
    seiche::testing::LastRowSink s;
    model.record(s);
    if (std::getenv("SEICHE_VERBOSE") && n_steps % 400 == 0)
      std::printf("t %.3f left %.4f right %.4f fx %.2f inv %g\n", t, s.values["water_level_left"],
                  s.values["water_level_right"], s.values["pressure_force_x"], s.values["n_invaders"]);
    // A leak through the plate would drive the two levels together: the mean
    // difference must not drift between the first and the second half of the
    // run (both levels also breathe by a few mm at this coarse dx while the
    // weakly compressible water settles; that is an oscillation, not a drift).
    const double diff = s.values["water_level_left"] - s.values["water_level_right"];
    if (t > 0.2 && t <= 0.6) diff_early += diff, ++n_early;
    if (t > 0.6) diff_late += diff, ++n_late;
    if (t > 0.5) {
      fx_sum += s.values["contact_force_x"] + s.values["pressure_force_x"];
      left_sum += s.values["water_level_left"];
      right_sum += s.values["water_level_right"];
      ++n_avg;
    }
    for (const Vec2& x : water->positions())
      ASSERT_FALSE(x.x() > x_plate + 1e-9 && x.x() < x_plate + w - 1e-9 && x.y() < h_plate - 1e-9)
          << "particle inside the plate at t = " << t;
  }
  EXPECT_EQ(water->n_particles(), n0);
  EXPECT_EQ(count_left(), n_left0) << "particles crossed the plate";
  // The water's load on the plate (its wall images, plus contact where they
  // do not stop a particle) is the hydrostatic load of the levels measured
  // over the averaging window (0.5 s to the end).
  const double hl = left_sum / n_avg, hr = right_sum / n_avg;
  const double fx_expected = 1000.0 * 9.81 * (hl * hl - hr * hr) / 2.0;
  const double fx_nominal = 1000.0 * 9.81 * (h_left * h_left - h_right * h_right) / 2.0;
  const double fx_mean = fx_sum / n_avg;
  diff_early /= n_early;
  diff_late /= n_late;
  std::printf("two compartments, rigid plate, dx = %.1f mm, %zu particles, %d steps: mean level difference "
              "%.2f mm (0.2-0.6 s), %.2f mm (0.6-%.1f s); mean levels %.2f / %.2f mm; mean F_x %.2f N/m "
              "(hydrostatic of the mean levels %.2f N/m, of the nominal levels %.2f N/m)\n",
              1e3 * p.dx, n0, n_steps, 1e3 * diff_early, 1e3 * diff_late, t_end, 1e3 * hl, 1e3 * hr, fx_mean,
              fx_expected, fx_nominal);
  EXPECT_LT(std::abs(diff_late - diff_early), 0.001);
  EXPECT_GT(diff_late, 0.035);
  EXPECT_NEAR(fx_mean, fx_expected, 0.05 * fx_expected);
}

// fluid.settle_time beside a rigid plate leaning by 1.5 degrees, in the
// low-dissipation water (Wendland C2, alpha = 0.02, delta-SPH 0.1,
// `no_tension`), dx = 3 mm. The lattice is cut to the plate, which its rows
// do not fit, and the settling moves the water up to it. The coupler keeps
// the settling particles out of the structures it holds (held_structure.h);
// without that, one particle drifted into the plate while the water settled
// and was thrown out at about 20 m/s at the first step (the water's kinetic
// energy 1.9 J/m at 1 ms). Asserted: no particle inside the plate after the
// settling, and the water's kinetic energy below 1e-4 J/m over the first
// 2 ms (1.5e-6 J/m measured at 1 ms, docs/fluid.md "Settling").
TEST(RigidPlateValidation, SettlingKeepsTheWaterOutOfALeaningPlate) {
  SceneCommon common;
  common.tank.length = 0.30;
  common.tank.height = 0.25;
  RigidWallParams plate;
  plate.name = "plate";
  plate.vertices = RigidWall::rectangle(Vec2(0.1485, 0.0), Vec2(0.003, 0.08), 1.5 * M_PI / 180.0);
  fluid::FluidParams p;
  p.dx = 0.003;
  p.water = {{Vec2(0.0, 0.0), Vec2(0.30, 0.10)}};
  p.threads = 1;
  p.kernel = fluid::KernelType::wendland_c2;
  p.smoothing_ratio = 1.33;
  p.viscosity.alpha = 0.02;
  p.viscosity.beta = 0.0;
  p.xsph = 0.0;
  p.delta = 0.1;
  p.free_surface = fluid::FluidParams::FreeSurface::no_tension;
  p.settle_time = 0.5;
  auto water = std::make_shared<fluid::FluidModel>(p, common, std::vector<std::vector<Vec2>>{plate.vertices});
  CouplingParams params;
  params.rigid_walls = {plate};
  CoupledModel model({water, water}, {}, params, common.body_force);
  model.start();
  int inside = 0;
  for (const Vec2& x : water->positions()) inside += point_in_polygon(x, plate.vertices);
  double t = 0.0, largest = 0.0;
  while (t < 0.002) {
    const double dt = model.stable_dt();
    model.step(t, dt);
    t += dt;
    largest = std::max(largest, model.kinetic_energy_fluid());
  }
  std::printf("rigid plate leaning 1.5 deg, dx 3 mm, settled 0.5 s: %d particles inside the plate, largest kinetic "
              "energy of the water over the first 2 ms %.2e J/m\n", inside, largest);
  EXPECT_EQ(inside, 0);
  EXPECT_LT(largest, 1e-4);
}
