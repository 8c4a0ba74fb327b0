// Unit tests of FluidModel: generation, stepping hooks, determinism, checks, output.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "fluid_test_util.h"
#include "seiche/core/errors.h"

using namespace seiche;
using namespace seiche::fluid;

TEST(FluidModel, PaperTankParticleCountMassAndHydrostaticStart) {
  FluidModel m(ftest::paper_tank(0.0015), ftest::paper_common());
  EXPECT_EQ(m.n_particles(), 200u * 67u);  // 0.30/1.5 mm x round(0.10/1.5 mm)
  // Mass = rho0 V plus the compression of the hydrostatic start (~ rho0 g H^2 / 2 / c0^2).
  const double m0 = 1000.0 * 0.30 * 0.10;
  EXPECT_GT(m.total_mass(), m0);
  EXPECT_LT(m.total_mass(), m0 * 1.01);
  EXPECT_NEAR(m.c0(), 10.0 * std::sqrt(9.81 * 0.10), 1e-12);
  EXPECT_NEAR(m.h(), 1.33 * 0.0015, 1e-15);
  // Nearly at rest: the first accelerations are small against g.
  double a_mean = 0.0;
  for (const Vec2& a : m.accelerations()) a_mean += a.norm() / m.n_particles();
  EXPECT_LT(a_mean, 0.1 * 9.81);
  EXPECT_NEAR(m.water_level(0.0), 0.10, 0.2 * 0.0015);
  EXPECT_NEAR(m.water_level(0.15), 0.10, 0.2 * 0.0015);
  EXPECT_NEAR(m.probe_pressure(Vec2(0.075, 0.0)), 981.0, 0.01 * 981.0);
  EXPECT_NEAR(m.probe_pressure(Vec2(0.075, 0.05)), 490.5, 0.01 * 490.5);
  EXPECT_EQ(m.probe_pressure(Vec2(0.075, 0.2)), 0.0);  // in air
  std::ostringstream os;
  m.describe(os);
  EXPECT_NE(os.str().find("13400"), std::string::npos);
}

TEST(FluidModel, StructuresLeaveOutLatticeSites) {
  const std::vector<std::vector<Vec2>> plate{
      {Vec2(0.1485, 0.0), Vec2(0.1515, 0.0), Vec2(0.1515, 0.08), Vec2(0.1485, 0.08)}};
  FluidModel m(ftest::paper_tank(0.0015), ftest::paper_common(), plate);
  EXPECT_GT(m.n_excluded_sites(), 0u);
  EXPECT_EQ(m.n_particles() + m.n_excluded_sites(), 200u * (53u + 13u));  // rows 1.509 mm below the top, 1.538 above
  for (const Vec2& p : m.positions()) {
    const bool inside = p.x() > 0.1485 - 0.00075 && p.x() < 0.1515 + 0.00075 && p.y() < 0.08 + 0.00075;
    ASSERT_FALSE(inside) << p.transpose();
  }
}


// The lattice is fitted to an upright plate's faces: beside each face and
// above its top the first particles stand dx/2 away, as beside a tank wall,
// whether or not the faces fall on the tank's lattice (dx = 3 mm puts the
// paper's faces on lattice sites, 1.5 mm on lattice lines; an off-centre
// plate neither), and also when the plate's settled outline bulges by 1e-7 m.
// A gap of up to one dx is a void the water falls into at the start (at
// 1.5 mm the rms speed was 1 cm/s after 0.4 ms and the tip drifted by 1 mm).
TEST(FluidModel, LatticeFitsAnUprightPlatesFaces) {
  const double bulge = 1e-7, t = 0.003, top = 0.08;
  for (double dx : {0.003, 0.0015, 0.002}) {
    for (double xc : {0.15, 0.1403}) {
      const double xl = xc - 0.5 * t - bulge, xr = xc + 0.5 * t + bulge;
      const std::vector<std::vector<Vec2>> plate{{Vec2(xl, 0.0), Vec2(xr, 0.0), Vec2(xr, top), Vec2(xl, top)}};
      FluidModel m(ftest::paper_tank(dx), ftest::paper_common(), plate);
      double gap_left = 1.0, gap_right = 1.0, gap_top = 1.0;
      for (const Vec2& p : m.positions()) {
        if (p.y() < top) {
          if (p.x() < xl) gap_left = std::min(gap_left, xl - p.x());
          if (p.x() > xr) gap_right = std::min(gap_right, p.x() - xr);
        } else if (p.x() > xl && p.x() < xr) {
          gap_top = std::min(gap_top, p.y() - top);
        }
      }
      const std::string where = "dx " + std::to_string(dx) + ", plate at x " + std::to_string(xc);
      // The rows run straight across the box: every row above the plate's top
      // continues beside it, so the lattice has no seam at the top's corners.
      std::vector<double> rows_beside, rows_above;
      for (const Vec2& p : m.positions()) {
        if (p.x() < xl) rows_beside.push_back(p.y());
        if (p.x() > xl && p.x() < xr) rows_above.push_back(p.y());
      }
      std::sort(rows_beside.begin(), rows_beside.end());
      ASSERT_FALSE(rows_above.empty()) << where;
      for (double y : rows_above) {
        const auto it = std::lower_bound(rows_beside.begin(), rows_beside.end(), y - 1e-9);
        ASSERT_TRUE(it != rows_beside.end() && std::abs(*it - y) < 1e-9) << where << ": row at y " << y;
      }
      // Half the fitted spacing: each piece holds a whole number n of cells, so
      // the spacing differs from dx by at most dx / (2 n) (n = 7 above the top
      // at dx = 3 mm: 2.86 mm).
      EXPECT_NEAR(gap_left, 0.5 * dx, 0.05 * dx) << where;
      EXPECT_NEAR(gap_right, 0.5 * dx, 0.05 * dx) << where;
      EXPECT_NEAR(gap_top, 0.5 * dx, 0.05 * dx) << where;
      // The tank's lattice holds round(0.30 / dx) x round(0.10 / dx) sites; the
      // plate takes about its own area of them.
      const double taken = static_cast<double>(m.n_excluded_sites());
      EXPECT_NEAR(taken, t * top / (dx * dx), 0.1 * t * top / (dx * dx) + 2.0 * top / dx) << where;
    }
  }
}

// A plate whose top is 0.4 mm under the surface (dx = 3 mm) leaves the sliver
// above it empty instead of filling it with one squeezed row.
TEST(FluidModel, SliverAboveAPlateStaysEmpty) {
  const double top = 0.0996;
  const std::vector<std::vector<Vec2>> plate{
      {Vec2(0.1485, 0.0), Vec2(0.1515, 0.0), Vec2(0.1515, top), Vec2(0.1485, top)}};
  FluidModel m(ftest::paper_tank(0.003), ftest::paper_common(), plate);
  for (const Vec2& p : m.positions()) ASSERT_FALSE(p.x() > 0.1485 && p.x() < 0.1515) << p.transpose();
}

TEST(FluidModel, SameResultForAnyThreadCount) {
  FluidParams p = ftest::paper_tank(0.004);
  p.perturbation_mode = 1;
  p.perturbation_amplitude = 0.01;
  p.reorder_every = 7;
  p.threads = 1;
  FluidModel a(p, ftest::paper_common());
  p.threads = 2;
  FluidModel b(p, ftest::paper_common());
  p.threads = 3;  // more threads than cores: the bands split three ways, unevenly
  FluidModel c(p, ftest::paper_common());
  double t = 0.0;
  for (int k = 0; k < 40; ++k) {
    const double dt = a.stable_dt();
    ASSERT_EQ(dt, b.stable_dt());
    ASSERT_EQ(dt, c.stable_dt());
    a.step(t, dt);
    b.step(t, dt);
    c.step(t, dt);
    t += dt;
  }
  for (std::size_t i = 0; i < a.n_particles(); ++i) {
    ASSERT_EQ(a.positions()[i], b.positions()[i]) << i;
    ASSERT_EQ(a.velocities()[i], b.velocities()[i]) << i;
    ASSERT_EQ(a.densities()[i], b.densities()[i]) << i;
    ASSERT_EQ(a.positions()[i], c.positions()[i]) << i;
    ASSERT_EQ(a.velocities()[i], c.velocities()[i]) << i;
    ASSERT_EQ(a.densities()[i], c.densities()[i]) << i;
  }
}

TEST(FluidModel, KickDriftKickHooks) {
  FluidParams p = ftest::paper_tank(0.005);
  p.xsph = 0.0;
  FluidModel a(p, ftest::paper_common()), b(p, ftest::paper_common());
  const double dt = 1e-4;
  const std::size_t i = a.n_particles() / 2;
  const Vec2 x0 = a.positions()[i], v0 = a.velocities()[i], a0 = a.accelerations()[i];
  a.begin_step(0.0, dt);
  b.begin_step(0.0, dt);
  EXPECT_EQ(a.positions_old()[i], x0);
  // Drift with the half-kick velocity.
  EXPECT_NEAR((a.positions()[i] - (x0 + dt * (v0 + 0.5 * dt * a0))).norm(), 0.0, 1e-15);
  // A correction moves the particle; an external force enters the final half kick.
  const Vec2 dx(1e-5, 0.0), dv(0.01, 0.0), f(0.0, 2.0);
  b.correct(i, dx, dv);
  b.add_force(i, f);
  EXPECT_EQ(b.positions()[i], a.positions()[i] + dx);
  a.end_step(0.0, dt);
  b.end_step(0.0, dt);
  const Vec2 expect_b = b.velocities()[i];
  // Rebuild what b's final velocity must be from its own half step and rates.
  const Vec2 v_half = v0 + 0.5 * dt * a0 + dv;
  EXPECT_NEAR((expect_b - (v_half + 0.5 * dt * (b.accelerations()[i] + f / b.masses()[i]))).norm(), 0.0, 1e-12);
  EXPECT_GT((b.velocities()[i] - a.velocities()[i]).norm(), 0.005);
  EXPECT_THROW(b.correct(i, dx, dv), RunError);  // outside a step
  EXPECT_THROW(b.end_step(dt, dt), RunError);
}

TEST(FluidModel, ParticleLeavingTheTankIsARunError) {
  FluidModel m(ftest::paper_tank(0.005), ftest::paper_common());
  m.begin_step(0.0, 1e-4);
  m.correct(3, Vec2(-1.0, 0.0), Vec2::Zero());
  try {
    m.end_step(0.0, 1e-4);
    FAIL() << "no RunError";
  } catch (const RunError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("particle left the tank"), std::string::npos) << w;
    EXPECT_NE(w.find("fluid particle 3 (id 3)"), std::string::npos) << w;
    EXPECT_NEAR(e.time(), 1e-4, 1e-12);
  }
}

TEST(FluidModel, NaNIsARunError) {
  FluidModel m(ftest::paper_tank(0.005), ftest::paper_common());
  m.begin_step(0.0, 1e-4);
  m.correct(5, Vec2::Zero(), Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0));
  EXPECT_THROW(m.end_step(0.0, 1e-4), RunError);
}

TEST(FluidModel, DensityOutOfRangeIsARunError) {
  FluidModel m(ftest::paper_tank(0.005), ftest::paper_common());
  m.begin_step(0.0, 1e-4);
  // Two particles squeezed onto each other compress violently.
  const std::size_t i = 10;
  m.correct(i, m.positions()[i + 1] - m.positions()[i] + Vec2(1e-6, 0.0), Vec2(-50.0, 0.0));
  try {
    m.end_step(0.0, 1e-4);
    for (int k = 0; k < 200; ++k) m.step(1e-4 * (k + 1), 1e-4);
    FAIL() << "no RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("fluid particle"), std::string::npos) << e.what();
  }
}

TEST(FluidModel, RecordSnapshotsAndMassConservation) {
  FluidParams p = ftest::paper_tank(0.005);
  p.gauges.push_back({"mid", Vec2(0.15, 0.0)});
  FluidModel m(p, ftest::paper_common());
  const double mass0 = m.total_mass();
  ftest::SeriesRecorder rec;
  ftest::run(m, 0.02, rec);
  EXPECT_EQ(m.total_mass(), mass0);
  for (const char* name : {"water_level_left", "water_level_right", "water_level_mid", "kinetic_energy_per_mass_fluid",
                           "mechanical_energy_fluid", "pressure_floor", "n_particles"})
    EXPECT_EQ(rec.data.count(name), 1u) << name;
  const auto snaps = m.snapshots();
  ASSERT_EQ(snaps.size(), 1u);
  EXPECT_EQ(snaps[0].name, "particles");
  EXPECT_EQ(snaps[0].points.size(), m.n_particles());
  ASSERT_GE(snaps[0].point_fields.size(), 3u);
  EXPECT_EQ(snaps[0].point_fields[0].name, "velocity");
  EXPECT_EQ(snaps[0].point_fields[0].n_components, 2);
  EXPECT_EQ(snaps[0].point_fields[1].name, "pressure");
  EXPECT_EQ(snaps[0].point_fields[2].name, "density");
}

TEST(FluidModel, MechanicalEnergyOfHydrostaticState) {
  // Potential energy of a column at rest: rho g L H^2 / 2 (per metre of width).
  FluidModel m(ftest::paper_tank(0.002), ftest::paper_common());
  EXPECT_NEAR(m.potential_energy(), 1000.0 * 9.81 * 0.30 * 0.01 / 2.0, 0.005 * 14.715);  // masses include the ~0.5 % compression
  EXPECT_EQ(m.kinetic_energy(), 0.0);
  EXPECT_GT(m.internal_energy(), 0.0);
  EXPECT_LT(m.internal_energy(), 0.01 * m.potential_energy());
}

// redo_final_pass (the coupler's load pass): against the same barriers it
// reproduces the step's end state and wall loads; against moved barriers it
// changes the wall loads and the particles next to the plate only; it is
// refused inside a step and (returns false) after a Shepard step.
TEST(FluidModel, RedoFinalPassAgainstNewBarriers) {
  FluidParams p = ftest::paper_tank(0.004);
  const std::vector<Vec2> outline{Vec2(0.1485, 0.0), Vec2(0.1515, 0.0), Vec2(0.1515, 0.08), Vec2(0.1485, 0.08)};
  auto barriers = [&](double shift) {
    std::vector<coupling::Barrier> b;
    for (int k = 0; k < 4; ++k) {
      coupling::Barrier e;
      e.a = outline[k] + Vec2(shift, 0.0);
      e.b = outline[(k + 1) % 4] + Vec2(shift, 0.0);
      b.push_back(e);
    }
    return b;
  };
  FluidModel a(p, ftest::paper_common(), {outline}), b(p, ftest::paper_common(), {outline});
  a.set_barriers(barriers(0.0));
  b.set_barriers(barriers(0.0));
  const double dt = 1e-4;
  for (FluidModel* m : {&a, &b}) {
    m->begin_step(0.0, dt);
    EXPECT_THROW(m->redo_final_pass(0.0, dt), RunError);
    m->end_step(0.0, dt);
  }
  b.set_barriers(barriers(0.0));
  ASSERT_TRUE(b.redo_final_pass(0.0, dt));
  for (std::size_t i = 0; i < a.n_particles(); ++i) {
    ASSERT_NEAR((a.velocities()[i] - b.velocities()[i]).norm(), 0.0, 1e-15) << i;
    ASSERT_NEAR(a.densities()[i], b.densities()[i], 1e-10) << i;
  }
  ASSERT_EQ(a.barrier_loads().size(), 4u);
  for (std::size_t q = 0; q < 4; ++q) EXPECT_NEAR((a.barrier_loads()[q].fa - b.barrier_loads()[q].fa).norm(), 0.0, 1e-12);
  // The plate 0.2 mm to the right: its left face (edge 3, from the top-left
  // corner down) is pushed less, its right face (edge 1) more.
  b.set_barriers(barriers(2e-4));
  ASSERT_TRUE(b.redo_final_pass(0.0, dt));
  EXPECT_LT(std::abs(b.barrier_loads()[3].fa.x()), std::abs(a.barrier_loads()[3].fa.x()));
  EXPECT_GT(std::abs(b.barrier_loads()[1].fa.x()), std::abs(a.barrier_loads()[1].fa.x()));
  std::size_t changed = 0;
  for (std::size_t i = 0; i < a.n_particles(); ++i) {
    const double d = (a.velocities()[i] - b.velocities()[i]).norm();
    const double dist = std::abs(a.positions()[i].x() - 0.15);
    if (dist > 0.0015 + 2.0 * a.h() + 2e-4) {  // beyond the kernel's reach
      ASSERT_NEAR(d, 0.0, 1e-15) << i;
    }
    if (d > 1e-12) ++changed;
  }
  EXPECT_GT(changed, 0u);
  EXPECT_EQ(b.n_steps(), a.n_steps());
  // A Shepard step cannot be taken back.
  p.shepard_every = 1;
  FluidModel c(p, ftest::paper_common(), {outline});
  c.set_barriers(barriers(0.0));
  c.begin_step(0.0, dt);
  c.end_step(0.0, dt);
  EXPECT_FALSE(c.redo_final_pass(0.0, dt));
}
