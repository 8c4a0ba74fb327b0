// Validation of the coupled model with the real plate (solid_dealii) in the
// real water (fluid_sph), issue 4: the scenes of configs/ at a coarse
// dx = 3 mm (about 3 300 particles) on one fluid thread, built and stepped
// through the application's own scene loader so the test sees exactly what
// `seiche run` builds. Each TEST is one run; ctest starts each in its own
// process. The printed line of each test is the measurement quoted in
// docs/coupler.md ("Validation with the real plate").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "scene_loader.h"
#include "test_sinks.h"
#include "seiche/core/analysis.h"
#include "seiche/coupler/coupled_model.h"
#include "seiche/coupler/geometry.h"
#include "seiche/solid/solid.h"

using namespace seiche;

namespace {

constexpr double kRho = 1000.0, kG = 9.81;
const std::string kConfigs = SEICHE_SOURCE_DIR "/configs/";
// Every run: coarse water on one thread, no output.
const std::vector<std::string> kCoarse = {"fluid.dx=0.003", "fluid.threads=1"};

struct CoupledRun {
  std::shared_ptr<Model> model;
  coupling::CoupledModel* coupled = nullptr;
  const solid::PlateSystem* plate = nullptr;
  std::vector<double> t;
  seiche::testing::SeriesSink s;
};

// Loads configs/<file> with the coarse settings and `extra` overrides, then
// steps it to t_end recording every step; `each` sees the model after each step.
void run_scene(CoupledRun& r, const std::string& file, std::vector<std::string> extra, double t_end,
               const std::function<void(double)>& each = {}) {
  std::vector<std::string> ov = kCoarse;
  ov.insert(ov.end(), extra.begin(), extra.end());
  r.model = app::load_scene(kConfigs + file, ov).model;
  r.coupled = dynamic_cast<coupling::CoupledModel*>(r.model.get());
  ASSERT_NE(r.coupled, nullptr) << file << " is not a coupled scene";
  ASSERT_GE(r.coupled->n_structures(), 1u);
  r.plate = dynamic_cast<const solid::PlateSystem*>(&r.coupled->structure(0));
  ASSERT_NE(r.plate, nullptr);
  r.coupled->start();
  double t = 0.0;
  r.t.push_back(t);
  r.coupled->record(r.s);
  while (t < t_end - 1e-12) {
    const double dt = std::min(r.coupled->stable_dt(), t_end - t);
    r.coupled->step(t, dt);
    t += dt;
    r.t.push_back(t);
    r.coupled->record(r.s);
    if (each) each(t);
  }
}

// Particles inside the plate's current outline (seiche::point_in_boundary).
int particles_inside(const CoupledRun& r) {
  std::vector<Vec2> nodes;
  for (std::size_t k = 0; k < r.plate->n_boundary_nodes(); ++k) nodes.push_back(r.plate->position(static_cast<int>(k)));
  std::vector<std::pair<int, int>> edges;
  for (const auto& e : r.plate->boundary_edges()) edges.emplace_back(e.a, e.b);
  // Inside by more than 3 um (1e-3 dx at 3 mm): a particle the contact
  // correction put on a face sits on the structure's state of that solve; the
  // final solve under the water's new load moves the face by nanometres
  // (1.4-2.9e-9 m seen on the top face at 3 mm).
  constexpr double kInsideTolerance = 3e-6;
  auto depth = [&](const Vec2& x) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : edges) d = std::min(d, coupling::point_edge_projection(x, nodes[a], nodes[b]).distance);
    return d;
  };
  int n = 0;
  for (const Vec2& x : r.coupled->particles().positions())
    n += point_in_boundary(x, nodes, edges) && depth(x) > kInsideTolerance;
  return n;
}

int particles_left_of(const CoupledRun& r, double x_mid) {
  int n = 0;
  for (const Vec2& x : r.coupled->particles().positions()) n += x.x() < x_mid;
  return n;
}

double mean(const CoupledRun& r, const std::string& name, double t0, double t1) {
  return analysis::mean_over_window(r.t, r.s[name], t0, t1);
}

double max_abs(const CoupledRun& r, const std::string& name, double t0) {
  double m = 0.0;
  const auto& v = r.s[name];
  for (std::size_t k = 0; k < v.size(); ++k)
    if (r.t[k] >= t0) m = std::max(m, std::abs(v[k]));
  return m;
}

// Tip deflection (m) of a cantilever of length L clamped at s = 0 under the
// line load q(s) (N/m per m of width), Euler-Bernoulli with bending stiffness
// EI: w_tip = int_0^L q(s) s^2 (3 L - s) / (6 EI) ds (Simpson, 2000 panels).
double cantilever_tip(double L, double EI, const std::function<double(double)>& q) {
  const int n = 2000;
  const double hs = L / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double s = i * hs;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * q(s) * s * s * (3.0 * L - s);
  }
  return sum * hs / 3.0 / (6.0 * EI);
}

}  // namespace

// The paper's tank and plate at rest (configs/submerged_plate_hydrostatic.yaml),
// the plate moved off the centre to x = 0.14 m so that nothing about the scene
// is mirror-symmetric (centred, the arithmetic is symmetric about the plate
// and its tip stays at 1e-13 m whatever the water does): the plate must stay
// upright (issue 4: |tip x| < 0.1 mm), the water push it equally from both
// sides and nothing get into it. Vertically the water presses only on the
// plate's top (its base is clamped to the floor, no water under it):
// F_y = -rho g (H - L) t; the root then carries weight + top load, whose
// effective part (minus the pressure at the root times the section) is the
// buoyant weight (issue 4's "axial force close to the buoyant weight").
// Measured: docs/coupler.md ("The submerged plate at rest with the ghost
// boundary"). With the mirror images of before the tip wandered by 0.86 mm
// and F_y was -0.16 N/m: the images left the plate's convex corners open.
TEST(PlateInWater, SubmergedPlateAtRestStaysUpright) {
  CoupledRun r;
  int inside_max = 0;
  run_scene(r, "submerged_plate_hydrostatic.yaml", {"solid.plates[0].base_center=[0.14,0.0]"}, 1.0, [&](double) {
    if (r.t.size() % 50 == 0) inside_max = std::max(inside_max, particles_inside(r));
  });
  const double tip = max_abs(r, "tip_displacement_x", 0.5);
  const double fx = mean(r, "pressure_force_x", 0.5, 1.0);
  const double fy = mean(r, "pressure_force_y", 0.5, 1.0) + mean(r, "contact_force_y", 0.5, 1.0);
  const double level = 0.5 * (mean(r, "water_level_left", 0.5, 1.0) + mean(r, "water_level_right", 0.5, 1.0));
  const double L = 0.08, th = 0.003;
  const double one_side = kRho * kG * (level * L - 0.5 * L * L);  // hydrostatic force on one face
  const double fy_top = -kRho * kG * (level - L) * th;
  const double weight = r.plate->mass() * kG;
  std::printf("submerged plate at rest, x = 0.14 m, dx 3 mm, 1 s: max |tip x| (0.5-1 s) %.4f mm; mean water force "
              "x %.4f N/m (one face: %.2f N/m), y %.4f N/m (top-face hydrostatic %.4f N/m); root axial force weight "
              "+ top load %.3f N/m (hydrostatic %.3f, effective: buoyant weight %.3f N/m); level %.2f mm; particles "
              "inside the plate (max) %d\n",
              1e3 * tip, fx, one_side, fy, fy_top, weight - fy, weight - fy_top, weight * (1.0 - kRho / 2000.0),
              1e3 * level, inside_max);
  EXPECT_LT(tip, 1.0e-4);
  EXPECT_LT(std::abs(fx), 0.001 * one_side);
  // The top face is one particle spacing wide at dx = 3 mm: its load within 20 %.
  EXPECT_NEAR(fy, fy_top, 0.2 * std::abs(fy_top));
  EXPECT_EQ(inside_max, 0);
  EXPECT_EQ(particles_inside(r), 0);
}

// configs/two_compartments.yaml: a stiff (1 GPa) plate taller than the water
// splits the tank into levels of 0.10 and 0.06 m; they must hold within 1 mm
// for 1 s and no particle may cross.
TEST(PlateInWater, StiffPlateKeepsTwoCompartments) {
  CoupledRun r;
  int n_left0 = -1;
  run_scene(r, "two_compartments.yaml", {}, 1.0, [&](double) {
    if (n_left0 < 0) n_left0 = particles_left_of(r, 0.15);
  });
  const double l0 = mean(r, "water_level_left", 0.05, 0.25), r0 = mean(r, "water_level_right", 0.05, 0.25);
  const double l1 = mean(r, "water_level_left", 0.8, 1.0), r1 = mean(r, "water_level_right", 0.8, 1.0);
  std::printf("two compartments, 1 GPa plate, dx 3 mm: levels %.2f / %.2f mm (0.05-0.25 s), %.2f / %.2f mm "
              "(0.8-1 s); particles left of the plate %d -> %d; max |tip x| %.4f mm\n",
              1e3 * l0, 1e3 * r0, 1e3 * l1, 1e3 * r1, n_left0, particles_left_of(r, 0.15),
              1e3 * max_abs(r, "tip_displacement_x", 0.0));
  EXPECT_NEAR(l1, l0, 0.001);
  EXPECT_NEAR(r1, r0, 0.001);
  EXPECT_NEAR(l0, 0.10, 0.003);
  EXPECT_NEAR(r0, 0.06, 0.003);
  EXPECT_EQ(particles_left_of(r, 0.15), n_left0);
}

// The same compartments with a softer plate (E = 400 MPa, quadratic elements
// so the mesh does not lock in bending): its mean tip deflection over the last
// half second against an Euler-Bernoulli cantilever under the hydrostatic
// pressure difference of the measured mean levels, within 5 %.
TEST(PlateInWater, SoftPlateBendsLikeACantileverUnderTheLevelDifference) {
  const double E = 4.0e8, nu = 0.3, th = 0.003, L = 0.12;
  CoupledRun r;
  run_scene(r, "two_compartments.yaml",
            {"solid.material.youngs_modulus=4.0e8", "solid.plates[0].degree=2", "solid.plates[0].elements=[2,40]"},
            1.0);
  const double w = mean(r, "tip_displacement_x", 0.5, 1.0);
  const double hl = mean(r, "water_level_left", 0.5, 1.0), hr = mean(r, "water_level_right", 0.5, 1.0);
  const double EI = E / (1.0 - nu * nu) * th * th * th / 12.0;  // plane strain
  auto q = [&](double s) { return kRho * kG * (std::max(0.0, hl - s) - std::max(0.0, hr - s)); };
  const double w_beam = cantilever_tip(L, EI, q);
  std::printf("two compartments, 400 MPa plate, dx 3 mm: mean tip x (0.5-1 s) %.4f mm, cantilever under the "
              "mean levels %.2f / %.2f mm: %.4f mm (%+.2f %%)\n",
              1e3 * w, 1e3 * hl, 1e3 * hr, 1e3 * w_beam, 100.0 * (w / w_beam - 1.0));
  ASSERT_GT(w_beam, 0.002);  // "a few millimetres"
  EXPECT_NEAR(w, w_beam, 0.05 * w_beam);
}

// configs/wet_free_vibration.yaml: the plate released from a 5 mm tip
// deflection in still water swings with the water around it: its period is
// longer than the dry plate's (the prestressed plate's first natural period).
// The wet swing rides on the sloshing it starts and does not centre on zero
// within 2 s, so the period is taken between successive maxima of the tip.
// With the ghost boundary the swing after the first is small (session 5, dx =
// 3 mm, first ghost velocity rule: the tip fell from 5 mm to 1.76 mm at
// 0.28 s, rose to 2.39 mm at 0.56 s, 1.75 mm at 1.18 s, 1.41 mm at 1.84 s), so
// maxima 0.2 mm prominent count.
TEST(PlateInWater, WetPeriodIsLongerThanDry) {
  CoupledRun r;
  run_scene(r, "wet_free_vibration.yaml", {}, 2.0);
  const double f_dry = r.plate->natural_frequencies(1).at(0);
  analysis::PeakOptions opt;
  opt.min_prominence = 2.0e-4;  // m: skips round-off wiggles, keeps the damped wet swing
  opt.min_separation = 0.1;     // s
  const auto peaks = analysis::find_peaks(r.t, r.s["tip_displacement_x"], opt);
  ASSERT_GE(peaks.size(), 2u) << "fewer than two swings of the wet plate in 2 s";
  const double wet = (peaks.back().time - peaks.front().time) / static_cast<double>(peaks.size() - 1);
  std::printf("wet free vibration, dx 3 mm: wet period %.4f s (%zu maxima, first at %.3f s), dry period %.4f s "
              "(f1 %.3f Hz), ratio %.2f\n",
              wet, peaks.size(), peaks.front().time, 1.0 / f_dry, f_dry, wet * f_dry);
  EXPECT_GT(wet, 1.5 / f_dry);
}

// The undamped coupled free oscillation (issue 4: "with no viscosity and no
// damping the coupled free oscillation gains no energy over 2 s"):
// configs/wet_free_vibration.yaml with Rayleigh damping, artificial viscosity
// and XSPH off (delta-SPH 0.1 kept: without it the inviscid water is unstable
// at dx = 3 mm, docs/fluid.md) and one load pass per step
// (coupling.load_iterations = 1). Energy: the water's mechanical energy
// (kinetic + potential + compression) plus the plate's kinetic, strain and
// gravity energy, averaged over 0.1 s windows (the water's acoustic period is
// 0.02 s). The water alone loses energy in these settings (delta-SPH, 0.03
// J/m in 2 s while its lattice relaxes) and the plate holds only 0.002 J/m,
// so a slow pump would hide under the loss over 2 s; "no gain" is asserted
// twice: no window above the first, and no window after 0.5 s above the one
// at 0.5 s. Measured without the load pass (explicit transfer): the second
// fails by +0.013 J/m (the total climbs from 1.3 s on); with the load held at
// the mean of t and t + dt instead of Wilson-theta's t + 1.42 dt the run gained
// 0.35 J/m by 0.2 s and inverted an element at 0.24 s (docs/coupler.md).
TEST(PlateInWater, UndampedWetFreeVibrationGainsNoEnergy) {
  CoupledRun r;
  run_scene(r, "wet_free_vibration.yaml",
            {"solid.damping.ratio=0", "fluid.viscosity.alpha=0", "fluid.viscosity.beta=0", "fluid.xsph=0",
             "fluid.density_diffusion.delta=0.1", "coupling.load_iterations=1"},
            2.0);
  const double m = r.plate->mass();
  const auto& ef = r.s["mechanical_energy_fluid"];
  const auto& ek = r.s["kinetic_energy_per_mass_solid"];
  const auto& es = r.s["strain_energy_solid"];
  const auto& eg = r.s["gravity_energy_solid"];
  ASSERT_EQ(ef.size(), r.t.size());
  ASSERT_EQ(es.size(), r.t.size());
  std::vector<double> e(r.t.size()), ep(r.t.size());
  for (std::size_t k = 0; k < e.size(); ++k) {
    ep[k] = m * ek[k] + es[k];
    e[k] = ef[k] + ep[k] + eg[k];
  }
  const double w = 0.1;  // s
  std::vector<double> window;
  for (int k = 0; k < 20; ++k) window.push_back(analysis::mean_over_window(r.t, e, k * w, (k + 1) * w));
  double gain = -1e300, gain_after = -1e300;
  for (std::size_t k = 1; k < window.size(); ++k) {
    gain = std::max(gain, window[k] - window[0]);
    if (k > 5) gain_after = std::max(gain_after, window[k] - window[5]);
  }
  double plate_max = 0.0;
  for (std::size_t k = 0; k < e.size(); ++k)
    if (r.t[k] >= 0.5) plate_max = std::max(plate_max, ep[k]);
  std::printf("undamped wet free vibration, dx 3 mm, 2 s, 1 load pass: plate release energy %.5f J/m; "
              "0.1 s means of the total: last - first %.5f J/m, largest above the first %.5f J/m, largest "
              "after 0.5 s above the 0.5-0.6 s window %.5f J/m; plate kinetic + strain after 0.5 s at most "
              "%.5f J/m\n",
              ep[0], window.back() - window[0], gain, gain_after, plate_max);
  EXPECT_LE(gain, 0.0);
  EXPECT_LE(gain_after, 0.0);
}

// fluid.settle_time: the plate released from a 2 mm tip deflection at t = 0
// in a low-dissipation water (alpha = 0.02, delta-SPH 0.1). The lattice is
// fitted to upright plates only, so beside the bent plate it leaves gaps and
// overlaps, which throw the water into motion at once: 1.5e-3 J/m of kinetic
// energy at 1 ms, 4 times the plate's release energy (3.5e-4 J/m). Settled
// for 0.1 s against the bent plate first, the water starts at rest: 8.5e-6
// J/m at 1 ms, the plate's own push. Asserted: settling removes at least 95 %
// of the start's kinetic energy at 1 ms (docs/fluid.md, "Settling").
TEST(PlateInWater, SettledWaterStartsAtRestBesideAReleasedPlate) {
  auto kinetic_at_1ms = [](const std::string& settle) {
    CoupledRun r;
    run_scene(r, "wet_free_vibration.yaml",
              {"solid.damping.ratio=0", "solid.plates[0].initial.release_tip_deflection=0.002",
               "fluid.viscosity.alpha=0.02", "fluid.viscosity.beta=0", "fluid.xsph=0",
               "fluid.density_diffusion.delta=0.1", "fluid.settle_time=" + settle},
              0.001);
    return r.s["kinetic_energy_fluid"].back();
  };
  const double plain = kinetic_at_1ms("0"), settled = kinetic_at_1ms("0.1");
  std::printf("released plate, dx 3 mm, low dissipation: water kinetic energy at 1 ms %.2e J/m unsettled, %.2e J/m "
              "after 0.1 s of settling\n", plain, settled);
  EXPECT_LT(settled, 0.05 * plain);
}

// coupling.bend_in: the same release, with the lattice cut to the upright
// plate and the plate bent into its release shape over the first half of
// 0.2 s of settling. The lattice cut to the bent outline leaves a void
// beside it, which the water falls into: 0.24 kg/m less water than beside
// the upright plate, 0.8 % (its rows do not fit the slanted faces). Asserted:
// the bent-in water has the upright plate's mass within 0.1 %, none of it is
// inside the bent plate after the settling, and it starts at rest as the
// settled water above does (docs/fluid.md, "Settling"). The tip at 1 ms is
// printed, not asserted: the hold never touches the plate.
TEST(PlateInWater, BentInPlateStartsInTheUprightPlatesWater) {
  const std::vector<std::string> low = {"solid.damping.ratio=0", "fluid.viscosity.alpha=0.02",
                                        "fluid.viscosity.beta=0", "fluid.xsph=0", "fluid.density_diffusion.delta=0.1"};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), low.begin(), low.end());
    return extra;
  };
  auto water_mass = [](const CoupledRun& r) {
    double m = 0.0;
    for (double mi : r.coupled->particles().masses()) m += mi;
    return m;
  };
  const std::string release = "solid.plates[0].initial.release_tip_deflection=";
  CoupledRun upright, cut, bent;
  run_scene(upright, "wet_free_vibration.yaml", with({release + "0"}), 0.0);  // the scene's own release is 5 mm
  run_scene(cut, "wet_free_vibration.yaml", with({release + "0.002"}), 0.0);
  run_scene(bent, "wet_free_vibration.yaml", with({release + "0.002", "fluid.settle_time=0.2", "coupling.bend_in=true"}),
            0.0);
  const double m_upright = water_mass(upright), m_cut = water_mass(cut), m_bent = water_mass(bent);
  const int inside = particles_inside(bent);  // after the settling
  for (double t = 0.0; t < 0.001 - 1e-12;) {
    const double dt = std::min(bent.coupled->stable_dt(), 0.001 - t);
    bent.coupled->step(t, dt);
    t += dt;
  }
  const double tip = bent.plate->tip_displacement().x();
  const double kinetic = bent.coupled->kinetic_energy_fluid();
  std::printf("bent-in release, dx 3 mm, 0.2 s of settling: water %.4f kg/m (upright plate %.4f, cut to the bent plate "
              "%.4f), %d particles inside the bent plate; at 1 ms the tip at %.4f mm, the water's kinetic energy "
              "%.2e J/m\n", m_bent, m_upright, m_cut, inside, 1e3 * tip, kinetic);
  EXPECT_NEAR(m_bent, m_upright, 1e-3 * m_upright);
  EXPECT_EQ(inside, 0);
  EXPECT_LT(kinetic, 1e-4);
}

// Water on rubber: a plate as dense as the water (density ratio 1, the
// hardest added-mass case for a partitioned scheme) under the paper's C1
// pulse from rest must stay stable.
TEST(PlateInWater, WaterOnRubberStaysStable) {
  CoupledRun r;
  run_scene(r, "paper/pulse_c1_wet.yaml", {"solid.material.density=1000"}, 1.0);
  const double tip = max_abs(r, "tip_displacement_x", 0.0);
  std::printf("water on rubber (plate density 1000 kg/m^3), C1 pulse, dx 3 mm, 1 s: max |tip x| %.2f mm, "
              "max overlap %.3g m\n",
              1e3 * tip, max_abs(r, "max_overlap", 0.0));
  EXPECT_GT(tip, 1.0e-3);
  EXPECT_LT(tip, 0.06);
  EXPECT_EQ(particles_inside(r), 0);
}
