// Validation cases (ctest label `validation`): scenes with reference values
// from docs/physics.md section 6 and a tolerance. Resolutions are coarse (dx =
// 3 mm in the paper's tank) so the whole fluid suite fits CI's budget; the
// convergence in dx is in docs/fluid.md (benchmarks/fluid/fluid_accuracy).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fluid_test_util.h"
#include "seiche/core/analysis.h"
#include "seiche/core/config.h"
#include "seiche/core/errors.h"

using namespace seiche;
using namespace seiche::fluid;

namespace {

double window_mean(const ftest::SeriesRecorder& rec, const std::string& name, double t0, double t1) {
  return analysis::mean_over_window(rec.time, rec.data.at(name), t0, t1);
}

}  // namespace

// The paper's tank at rest, dx = 3 mm (3 300 particles), 1.5 s.
TEST(FluidValidation, HydrostaticTank) {
  FluidParams p = ftest::paper_tank(0.003);
  FluidModel m(p, ftest::paper_common());
  const std::size_t n0 = m.n_particles();
  const double mass0 = m.total_mass();
  ftest::SeriesRecorder rec;
  ftest::run(m, 1.5, rec, 0.005);
  const double p_floor = window_mean(rec, "pressure_floor", 1.0, 1.5);
  const auto& ke = rec.data.at("kinetic_energy_per_mass_fluid");
  const double ke_max = *std::max_element(ke.begin(), ke.end());
  const double ke_end = window_mean(rec, "kinetic_energy_per_mass_fluid", 1.3, 1.5);
  std::printf("hydrostatic dx=3mm: %lld steps, floor pressure %.2f Pa (981), KE max %.3e end %.3e J/kg, level L %.5f R %.5f\n", static_cast<long long>(m.n_steps()),
              p_floor, ke_max, ke_end, rec.data.at("water_level_left").back(), rec.data.at("water_level_right").back());
  EXPECT_NEAR(p_floor, 981.0, 0.02 * 981.0);
  EXPECT_EQ(m.n_particles(), n0);
  EXPECT_EQ(m.total_mass(), mass0);
  EXPECT_LT(ke_end, 0.25 * ke_max);  // the start-up motion has decayed
  EXPECT_LT(ke_end, 1e-6);           // rms speed below 1.4 mm/s
  EXPECT_NEAR(rec.data.at("water_level_left").back(), 0.10, 0.002);
}

// Dam break: a column a = 5 cm wide, 2a high at the left wall of the paper's
// tank, dx = a / 40, the paper's alpha = 1. Front: the largest x of a particle
// touching the floor (y < 2 dx), Z = x / a against T = t sqrt(2 g / a).
namespace {

struct FrontHistory {
  std::vector<double> T, Z;
  double at(double t) const { return analysis::interpolate(T, Z, t); }
};

FrontHistory dam_break_front(FluidParams::Walls walls, double T_end, FluidParams p = FluidParams{}) {
  const double a = 0.05, dx = a / 40.0;
  p.dx = dx;
  p.walls = walls;
  p.water = {{Vec2(0.0, 0.0), Vec2(a, 2.0 * a)}};
  FluidModel m(p, ftest::paper_common());
  const double t_scale = std::sqrt(a / (2.0 * 9.81));  // t = T sqrt(a / 2g)
  FrontHistory h;
  double t = 0.0;
  while (t < T_end * t_scale) {
    const double dt = m.stable_dt();
    m.step(t, dt);
    t += dt;
    double front = 0.0;
    for (const Vec2& x : m.positions())
      if (x.y() < 2.0 * dx) front = std::max(front, x.x());
    h.T.push_back(t / t_scale);
    h.Z.push_back(front / a);
  }
  return h;
}

// Martin & Moyce (1952), read from their figure (docs/physics.md section 6).
const std::vector<std::pair<double, double>> kMartinMoyce{
    {0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995}, {3.345, 4.134}};

// DualSPHysics 5.4, mDBC free slip, alpha = 1, the same column at the same
// dx (a / 40), run on this project's machine kind (docs/physics.md section 6).
const std::vector<std::pair<double, double>> kPeerFreeSlip{{0.5, 1.110}, {1.0, 1.427}, {1.5, 1.892},
                                                           {2.0, 2.451}, {2.5, 3.081}, {3.0, 3.764}};

void print_against_experiment(const FrontHistory& h, const char* label) {
  for (const auto& [T, Z] : kMartinMoyce) {
    if (T > h.T.back()) break;
    std::printf("dam break %s a/dx = 40, T = %.3f: Z = %.3f (Martin & Moyce %.3f, %+.1f %%)\n", label, T, h.at(T), Z,
                100.0 * (h.at(T) / Z - 1.0));
  }
}

}  // namespace

// Free-slip walls against a peer code on the same column at the same dx:
// DualSPHysics 5.4 with its modified dynamic boundary in free-slip mode and
// alpha = 1 (docs/physics.md section 6). Within 3 % at T = 0.5 .. 3. The
// inviscid front runs 7-12 % ahead of the experiment, whose floor has friction
// (docs/fluid.md, "Walls").
TEST(FluidValidation, DamBreakFreeSlipFrontMatchesPeerCode) {
  const FrontHistory h = dam_break_front(FluidParams::Walls::free_slip, 3.05);
  for (const auto& [T, Z] : kPeerFreeSlip) {
    std::printf("dam break free slip a/dx = 40, T = %.1f: Z = %.3f (DualSPHysics mDBC free slip %.3f, %+.1f %%)\n", T,
                h.at(T), Z, 100.0 * (h.at(T) / Z - 1.0));
    EXPECT_NEAR(h.at(T), Z, 0.03 * Z) << "T = " << T;
  }
  print_against_experiment(h, "free slip");
}

// No-slip walls (fluid.walls: no_slip), the paper's alpha = 1. The wall
// friction of the artificial viscosity (nu = alpha h c0 / 8 = 2.1e-3 m^2/s
// here, 2 000 times water's) holds the front back: within 5 % of the
// experiment while T <= 1.22, and behind the free-slip front at every later
// T by more than the free-slip test's tolerance. Later it falls behind the
// experiment (-4.6 % at T = 2, -12.7 % at T = 3.35 at a/40; about half that at
// a/80, since the friction scales with h): docs/fluid.md, "Walls".
TEST(FluidValidation, DamBreakNoSlipFrontIsHeldBackByTheWall) {
  const FrontHistory h = dam_break_front(FluidParams::Walls::no_slip, 3.4);
  print_against_experiment(h, "no slip");
  for (const auto& [T, Z] : kMartinMoyce) {
    if (T <= 1.22) {
      EXPECT_NEAR(h.at(T), Z, 0.05 * Z) << "T = " << T;
    }
  }
  for (const auto& [T, Z] : kPeerFreeSlip) {
    if (T >= 1.0) {
      EXPECT_LT(h.at(T), 0.97 * Z) << "T = " << T;
    }
  }
}

// A low-dissipation water (alpha = 0.02, beta = 0, no delta-SPH; or no
// viscosity at all with delta-SPH 0.1) with the continuity density stops at
// t = 0.088 s (0.25 s) when a particle thrown off the front stretches below
// half of rho0 (`seiche run configs/dam_break.yaml --set
// fluid.viscosity.alpha=0.02 --set fluid.viscosity.beta=0`). With
// fluid.free_surface: no_tension a surface particle takes no tension and keeps
// rho0 once it leaves: both run on to T = 3. With delta-SPH the front is not
// behind the viscous peer's (alpha = 1; 3 % as that test) and behind the
// ideal shallow-water front Z = 1 + 2T (Ritter); measured +5 .. +11 %. Without
// delta-SPH single particles run ahead along the floor (+47 % at T = 1), so
// only its completion is asserted (docs/fluid.md, "The free surface").
TEST(FluidValidation, DamBreakLowDissipationRunsThroughWithoutSurfaceTension) {
  struct Case {
    const char* label;
    double alpha, delta;
  };
  for (const Case& c : {Case{"alpha = 0.02, no delta", 0.02, 0.0}, Case{"alpha = 0, delta = 0.1", 0.0, 0.1}}) {
    FluidParams p;
    p.viscosity.alpha = c.alpha;
    p.viscosity.beta = 0.0;
    p.delta = c.delta;
    p.free_surface = FluidParams::FreeSurface::no_tension;
    const FrontHistory h = dam_break_front(FluidParams::Walls::free_slip, 3.05, p);
    ASSERT_GE(h.T.back(), 3.0) << c.label;
    for (const auto& [T, Z] : kPeerFreeSlip) {
      std::printf("dam break no tension, %s, T = %.1f: Z = %.3f (DualSPHysics mDBC free slip, alpha = 1: %.3f, %+.1f %%)\n",
                  c.label, T, h.at(T), Z, 100.0 * (h.at(T) / Z - 1.0));
      if (c.delta > 0.0) {
        EXPECT_GT(h.at(T), 0.97 * Z) << c.label << ", T = " << T;
        EXPECT_LT(h.at(T), 1.0 + 2.0 * T) << c.label << ", T = " << T;
      }
    }
  }
}

namespace {

struct SloshResult {
  double frequency = 0.0;      // the mean crossings
  double frequency_dft = 0.0;  // the spectral peak
  double frequency_fit = 0.0;  // the damped sine fitted to the gauge (measured_sloshing_frequency)
  double damping_ratio = 0.0;  // the peaks' log decrement
  double peak_ratio = 0.0;
};

// Free sloshing in the paper's tank, first mode released from rest,
// amplitude 3 mm (eta / H = 0.03, linear), dx = 3 mm, 3 s (4 periods).
SloshResult free_sloshing(const FluidParams& base, double t_end) {
  FluidParams p = base;
  p.perturbation_mode = 1;
  p.perturbation_amplitude = 0.003;
  FluidModel m(p, ftest::paper_common());
  ftest::SeriesRecorder rec;
  ftest::run(m, t_end, rec, 0.0025);
  ftest::MetaRecorder meta;
  m.finish(meta, rec.time, rec.as_list());
  SloshResult r;
  const auto value = [&](const char* key, double otherwise) {
    return meta.values.count(key) ? meta.values[key] : otherwise;
  };
  r.frequency = value("measured_sloshing_frequency_crossings", 0.0);
  r.frequency_dft = value("measured_sloshing_frequency_dft", 0.0);
  r.frequency_fit = value("measured_sloshing_frequency", 0.0);
  r.damping_ratio = value("sloshing_damping_ratio_peaks", -1.0);
  r.peak_ratio = value("sloshing_peak_ratio_per_cycle", 0.0);
  return r;
}

}  // namespace

TEST(FluidValidation, FreeSloshingPaperSettings) {
  const SloshResult r = free_sloshing(ftest::paper_tank(0.003), 3.0);
  std::printf("free sloshing, alpha = 1 (paper), dx = 3 mm: f = %.4f Hz (1.425, %+.2f %%; DFT %.4f; fit %.4f), zeta = %.4f, peak ratio/cycle %.3f\n",
              r.frequency, 100.0 * (r.frequency / 1.425 - 1.0), r.frequency_dft, r.frequency_fit, r.damping_ratio, r.peak_ratio);
  RecordProperty("frequency_hz", std::to_string(r.frequency));
  RecordProperty("peak_ratio_per_cycle", std::to_string(r.peak_ratio));
  EXPECT_NEAR(r.frequency, 1.425, 0.02 * 1.425);
  // The fitted damped sine says +2.3 % (the crossings about the record's
  // mean, +1.2 %, are biased by the decay of zeta = 0.07 over 4 cycles):
  // the uncorrected pressure gradient's lattice error (docs/fluid.md, "Speed
  // against error"); held to 3 %.
  EXPECT_NEAR(r.frequency_fit, 1.425, 0.03 * 1.425);
}

// fluid.gradient_correction: kernel (docs/fluid.md, "Why the gradient
// correction"). The floor carries the weight of the water (its mass, which
// includes the hydrostatic compression, times g over the length) within
// 0.3 % (+0.04 % measured, against -1.33 % uncorrected at this dx), and the paper's
// sloshing frequency comes within 0.5 % of linear theory (-0.24 % measured,
// against +1.19 % uncorrected); 3 mm, as the tests above.
TEST(FluidValidation, KernelCorrectionCarriesTheWeightAndSloshesAtTheLinearFrequency) {
  FluidParams p = ftest::paper_tank(0.003);
  p.gradient_correction = FluidParams::GradientCorrection::kernel;
  {
    FluidModel m(p, ftest::paper_common());
    ftest::SeriesRecorder rec;
    ftest::run(m, 0.6, rec, 0.005);
    const double p_floor = window_mean(rec, "pressure_floor", 0.4, 0.6);
    const double weight = m.total_mass() * 9.81 / 0.30;
    std::printf("kernel correction, dx = 3 mm: floor pressure %.2f Pa, weight %.2f Pa (%+.2f %%)\n", p_floor, weight,
                100.0 * (p_floor / weight - 1.0));
    EXPECT_NEAR(p_floor, weight, 0.003 * weight);
  }
  const SloshResult r = free_sloshing(p, 3.0);
  std::printf("kernel correction, alpha = 1, dx = 3 mm: f = %.4f Hz (1.425, %+.2f %%; DFT %.4f; fit %.4f, %+.2f %%), zeta = %.4f\n",
              r.frequency, 100.0 * (r.frequency / 1.425 - 1.0), r.frequency_dft, r.frequency_fit,
              100.0 * (r.frequency_fit / 1.425 - 1.0), r.damping_ratio);
  EXPECT_NEAR(r.frequency, 1.425, 0.005 * 1.425);
  EXPECT_NEAR(r.frequency_fit, 1.425, 0.005 * 1.425);
}

TEST(FluidValidation, FreeSloshingLowDissipation) {
  FluidParams p = ftest::paper_tank(0.003);
  // Low dissipation as DualSPHysics users set it: alpha = 0.02 with delta-SPH
  // (without delta, alpha = 0.02 lets the pressure noise throw particles off
  // the surface within 0.25 s at this resolution).
  p.viscosity.alpha = 0.02;
  p.viscosity.beta = 0.0;
  p.delta = 0.1;
  const SloshResult r = free_sloshing(p, 3.0);
  std::printf("free sloshing, alpha = 0.02, delta = 0.1, dx = 3 mm: f = %.4f Hz (1.425, %+.2f %%; DFT %.4f; fit %.4f), zeta = %.4f, peak ratio/cycle %.3f\n",
              r.frequency, 100.0 * (r.frequency / 1.425 - 1.0), r.frequency_dft, r.frequency_fit, r.damping_ratio, r.peak_ratio);
  // Measured: +1.7 % at dx = 3 mm (both the crossings and the spectral peak),
  // against +1.2 % with alpha = 1; held to 3 %, as the scatter of the
  // crossings with the time step reaches +1.8 % (docs/fluid.md).
  EXPECT_NEAR(r.frequency, 1.425, 0.03 * 1.425);
  // Far less dissipative than alpha = 1 (0.63 per cycle). The ratio takes
  // one of two values, 0.94 or 0.88-0.91, as the time step changes (cfl
  // 0.05-0.3, with no order in cfl: docs/fluid.md, "The time step's error"),
  // so the bound sits below both.
  EXPECT_GT(r.peak_ratio, 0.85);
  EXPECT_LT(r.peak_ratio, 1.0);  // and not growing
}

// fluid.shifting: fickian. A low-dissipation water at rest (alpha = 0.02,
// delta-SPH 0.1, dx = 3 mm) does not stay at rest on its initial lattice:
// from about 0.6 s the lattice gives way from the floor up and the water's
// kinetic energy reaches 3e-3 J/m near 0.8 s (9 times the release energy
// of the paper's plate at 2 mm). With the shifting it stays below 1e-5
// J/m for 1.5 s (measured 4.9e-6; at cfl 0.3 1.4e-5, docs/fluid.md, "The
// time step's error"); docs/fluid.md, "Particle shifting".
namespace {
// The low-dissipation water at rest of rung 6 (alpha = 0.02, beta = 0, no
// XSPH, delta-SPH 0.1) run for t_end; returns its largest kinetic energy (J/m).
double run_low_dissipation_at_rest(FluidModel& m, double t_end) {
  ftest::SeriesRecorder rec;
  ftest::run(m, t_end, rec, 0.01);
  double e = 0.0;
  for (double k : rec.data.at("kinetic_energy_per_mass_fluid")) e = std::max(e, k * m.total_mass());
  return e;
}

FluidParams low_dissipation(FluidParams p) {
  p.viscosity.alpha = 0.02;
  p.viscosity.beta = 0.0;
  p.xsph = 0.0;
  p.delta = 0.1;
  return p;
}
}  // namespace

TEST(FluidValidation, ShiftingKeepsALowDissipationWaterAtRest) {
  auto largest_kinetic = [](FluidParams p) {
    FluidModel m(low_dissipation(p), ftest::paper_common());
    return run_low_dissipation_at_rest(m, 1.5);
  };
  FluidParams p = ftest::paper_tank(0.003);
  const double plain = largest_kinetic(p);
  p.shifting = FluidParams::Shifting::fickian;
  const double shifted = largest_kinetic(p);
  std::printf("still water, alpha = 0.02, delta = 0.1, dx = 3 mm, 1.5 s: largest kinetic energy %.2e J/m without "
              "shifting, %.2e J/m with\n", plain, shifted);
  EXPECT_GT(plain, 100.0 * shifted);  // the collapse the shifting prevents
  EXPECT_LT(shifted, 1e-5);
}

// The same low-dissipation water at rest without shifting, after 1 s: with
// the cubic spline it has left its lattice for pairs of particles (the
// median distance to the nearest neighbour falls from 0.99 dx to 0.46 dx),
// with Wendland C2 at h = 1.5 dx it keeps its spacing (1.00 dx).
TEST(FluidValidation, WendlandKernelKeepsALowDissipationWaterOffPairs) {
  auto median_nearest = [](FluidParams p, double* kinetic) {
    FluidModel m(low_dissipation(p), ftest::paper_common());
    *kinetic = run_low_dissipation_at_rest(m, 1.0);
    const auto& x = m.positions();
    std::vector<double> nearest(x.size(), 1e300);
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t j = i + 1; j < x.size(); ++j) {
        const double d = (x[i] - x[j]).squaredNorm();
        nearest[i] = std::min(nearest[i], d);
        nearest[j] = std::min(nearest[j], d);
      }
    std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
    return std::sqrt(nearest[nearest.size() / 2]) / p.dx;
  };
  FluidParams p = ftest::paper_tank(0.003);
  double e_cubic = 0.0, e_wendland = 0.0;
  const double cubic = median_nearest(p, &e_cubic);
  p.kernel = KernelType::wendland_c2;
  p.smoothing_ratio = 1.5;
  const double wendland = median_nearest(p, &e_wendland);
  std::printf("still water, alpha = 0.02, delta = 0.1, dx = 3 mm, 1 s: median nearest neighbour %.3f dx (cubic spline, "
              "h = 1.33 dx), %.3f dx (Wendland C2, h = 1.5 dx); largest kinetic energy %.2e / %.2e J/m\n",
              cubic, wendland, e_cubic, e_wendland);
  EXPECT_LT(cubic, 0.6);
  EXPECT_GT(wendland, 0.9);
  EXPECT_LT(e_wendland, 1e-5);
}

// Hard case: resonant sine forcing (1.425 Hz, 1.5 m/s^2) for 10 s: breaking
// waves that run up the walls; stable, no particle lost, energy bounded.
TEST(FluidValidation, ResonantSineForcingTenSeconds) {
  const ConfigNode root = ConfigNode::load_string(
      "excitation: {type: sine, amplitude: 1.5, frequency: 1.425, duration: 10}\n", {}, "scene.yaml");
  SceneCommon c = ftest::paper_common();
  c.body_force.excitation = make_excitation(root.child("excitation"), ".");
  FluidModel m(ftest::paper_tank(0.003), c);
  const std::size_t n0 = m.n_particles();
  ftest::SeriesRecorder rec;
  ASSERT_NO_THROW(ftest::run(m, 10.0, rec, 0.01));
  EXPECT_EQ(m.n_particles(), n0);
  const auto& e = rec.data.at("mechanical_energy_fluid");
  const auto& l = rec.data.at("water_level_left");
  const double e0 = e.front();
  const double e_max = *std::max_element(e.begin(), e.end());
  const double l_max = *std::max_element(l.begin(), l.end());
  std::printf("sine 10 s: mechanical energy start %.3f max %.3f J/m, left level max %.4f m, steps %lld\n", e0, e_max,
              l_max, static_cast<long long>(m.n_steps()));
  // Bounded: the work of the table cannot be more than a few times the rest energy.
  EXPECT_LT(e_max, 2.0 * e0);
  EXPECT_GT(l_max, 0.13);  // large waves did develop
  for (double v : e) ASSERT_TRUE(std::isfinite(v));
}
