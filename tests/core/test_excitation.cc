// Excitations: closed-form pulse values (docs/physics.md section 5), a/v/d
// consistency by independent numerical integration for every type, the PEER
// AT2 reader on the El Centro record, scaling, and malformed inputs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seiche/core/analysis.h"
#include "seiche/core/config.h"
#include "seiche/core/errors.h"
#include "seiche/core/excitations.h"

namespace {

using namespace seiche;
constexpr double pi = 3.14159265358979323846;

// The record the repository carries (data/ground_motions/README.md).
std::string elcentro_path() {
  return std::string(SEICHE_SOURCE_DIR) + "/data/ground_motions/elcentro_1940_ns_peknold.at2";
}

std::string elcentro_dir() { return std::filesystem::path(elcentro_path()).parent_path().string(); }

std::shared_ptr<const Excitation> build(const std::string& yaml, const std::string& dir = "") {
  ConfigNode root = ConfigNode::load_string(yaml, {}, "scene.yaml");
  auto e = make_excitation(root.child("excitation"), dir);
  root.check_no_unknown_keys();
  return e;
}

// Message of the InputError thrown by build(), or "" when none is thrown.
std::string build_error(const std::string& yaml, const std::string& dir = "") {
  try {
    build(yaml, dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Max |f| over [t0, t1] by dense sampling refined with analysis::find_peaks
// (parabolic vertex through the three samples around the discrete extremum).
double peak_abs(const std::function<double(double)>& f, double t0, double t1, double* at = nullptr) {
  const int n = 20001;
  std::vector<double> t(n), y(n);
  for (int i = 0; i < n; ++i) {
    t[i] = t0 + (t1 - t0) * i / (n - 1);
    y[i] = std::abs(f(t[i]));
  }
  double best = 0.0, best_t = t0;
  for (const auto& p : analysis::find_peaks(t, y)) if (p.value > best) { best = p.value; best_t = p.time; }
  for (int i : {0, n - 1}) if (y[i] > best) { best = y[i]; best_t = t[i]; }
  if (at) *at = best_t;
  return best;
}

// Integral of f over [a, b] by composite Simpson (independent of the closed forms).
double simpson(const std::function<double(double)>& f, double a, double b, int n = 4000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

// v(b) - v(a) = int a, d(b) - d(a) = int v over consecutive sub-intervals that
// split at the given break points (where a may jump).
void expect_consistent(const Excitation& e, double t0, double t1, std::vector<double> breaks,
                       double tol_v, double tol_d, int n_simpson = 4000) {
  breaks.push_back(t0);
  breaks.push_back(t1);
  std::sort(breaks.begin(), breaks.end());
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double a = breaks[k], b = breaks[k + 1];
    if (a < t0 || b > t1 || !(b > a)) continue;
    // A small inset keeps a jump of a at a break out of the quadrature.
    const double ia = a + 1e-12, ib = b - 1e-12;
    const double dv = simpson([&](double t) { return e.acceleration(t); }, ia, ib, n_simpson);
    const double dd = simpson([&](double t) { return e.velocity(t); }, ia, ib, n_simpson);
    EXPECT_NEAR(e.velocity(ib) - e.velocity(ia), dv, tol_v) << e.describe() << " on [" << a << ", " << b << "]";
    EXPECT_NEAR(e.displacement(ib) - e.displacement(ia), dd, tol_d) << e.describe() << " on [" << a << ", " << b << "]";
  }
}

MakrisBlackPulse pulse(MakrisBlackPulse::Type type, int n = 1) {
  MakrisBlackPulse::Params p;
  p.type = type;
  p.n = n;
  p.period = 0.6;
  p.amplitude = 1.57;
  return MakrisBlackPulse(p);
}

// Small input files live in a folder of this process (ctest runs tests in
// parallel processes), removed when the process ends.
struct ScratchDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("seiche_test_excitation_" + std::to_string(::getpid()));
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::string write_file(const std::string& name, const std::string& text) {
  static ScratchDir scratch;
  const auto& dir = scratch.path;
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

const char* at2_header =
    "TEST RECORD\nsynthetic\nThe units are (g)\nNPTS=     5, DT= .01000 SEC\n";

// --- Makris-Black pulses ---------------------------------------------------------

TEST(MakrisBlack, PhaseSolvesItsEquation) {
  EXPECT_NEAR(makris_black_phase(1) / pi, 0.0697, 5e-5);  // docs/physics.md: 0.0697 pi
  EXPECT_NEAR(makris_black_phase(2) / pi, 0.04098, 5e-6);  // docs/excitations.md
  for (int n : {1, 2, 3, 7, 50}) {
    const double phi = makris_black_phase(n);
    EXPECT_GT(phi, 0.0);
    EXPECT_LT(phi, 0.5 * pi);
    EXPECT_NEAR(2.0 * std::cos(phi), ((2 * n + 1) * pi - 2.0 * phi) * std::sin(phi), 1e-12) << "n = " << n;
  }
  // More cycles: the phase needed to close the displacement shrinks.
  EXPECT_LT(makris_black_phase(2), makris_black_phase(1));
}

TEST(MakrisBlack, PulseAPeakVelocityAndPermanentDisplacement) {
  const auto a = pulse(MakrisBlackPulse::Type::A);
  double at = 0.0;
  EXPECT_NEAR(peak_abs([&](double t) { return a.velocity(t); }, 0.0, 1.0, &at), 0.300, 5e-4);
  EXPECT_NEAR(at, 0.3, 1e-4);  // half the period
  EXPECT_NEAR(a.displacement(0.6), 0.0900, 5e-5);  // 90.0 mm
  EXPECT_NEAR(a.displacement(2.0), a.displacement(0.6), 1e-12);  // stays there
  EXPECT_NEAR(a.velocity(2.0), 0.0, 1e-12);
  EXPECT_EQ(a.acceleration(-0.1), 0.0);
  EXPECT_EQ(a.displacement(-0.1), 0.0);
  EXPECT_EQ(a.acceleration(0.61), 0.0);
  EXPECT_NEAR(a.acceleration(0.15), 1.57, 1e-12);  // a_p sin(pi / 2)
  EXPECT_NEAR(a.duration(), 0.6, 1e-15);
}

TEST(MakrisBlack, PulseBPeakDisplacementReturnsToZero) {
  const auto b = pulse(MakrisBlackPulse::Type::B);
  double at = 0.0;
  EXPECT_NEAR(peak_abs([&](double t) { return b.displacement(t); }, 0.0, 1.0, &at), 0.0286, 5e-5);
  EXPECT_NEAR(at, 0.3, 1e-4);
  EXPECT_NEAR(b.velocity(0.6), 0.0, 1e-12);
  EXPECT_NEAR(b.displacement(0.6), 0.0, 1e-12);
  EXPECT_NEAR(b.displacement(3.0), 0.0, 1e-12);
  EXPECT_NEAR(b.acceleration(1e-9), 1.57, 1e-6);  // a jumps to a_p at the start
}

TEST(MakrisBlack, PulseC1DurationPeakDisplacementAndRest) {
  const auto c = pulse(MakrisBlackPulse::Type::C, 1);
  EXPECT_NEAR(c.duration(), 0.858, 5e-4);
  EXPECT_NEAR(peak_abs([&](double t) { return c.displacement(t); }, 0.0, 1.5), 0.0195, 5e-5);
  EXPECT_NEAR(c.velocity(c.end_time()), 0.0, 1e-12);
  EXPECT_NEAR(c.displacement(c.end_time()), 0.0, 1e-12);
  EXPECT_NEAR(c.displacement(5.0), 0.0, 1e-12);
  for (int n : {2, 3, 10}) {
    const auto cn = pulse(MakrisBlackPulse::Type::C, n);
    EXPECT_NEAR(cn.displacement(cn.end_time() + 1.0), 0.0, 1e-12) << "C" << n;
    EXPECT_NEAR(cn.duration(), (n + 0.5 - cn.phase() / pi) * 0.6, 1e-12);
  }
}

TEST(MakrisBlack, StartTimeShiftsEverything) {
  MakrisBlackPulse::Params p;
  p.type = MakrisBlackPulse::Type::C;
  p.period = 0.6;
  p.amplitude = 1.57;
  p.start = 0.25;
  const MakrisBlackPulse late(p);
  const auto early = pulse(MakrisBlackPulse::Type::C);
  for (double t : {0.1, 0.3, 0.7, 1.2}) {
    EXPECT_NEAR(late.acceleration(t + 0.25), early.acceleration(t), 1e-12);
    EXPECT_NEAR(late.displacement(t + 0.25), early.displacement(t), 1e-12);
  }
  EXPECT_EQ(late.velocity(0.2), 0.0);
}

TEST(Consistency, PulsesIntegrateToTheirVelocityAndDisplacement) {
  for (const auto& e : {pulse(MakrisBlackPulse::Type::A), pulse(MakrisBlackPulse::Type::B),
                        pulse(MakrisBlackPulse::Type::C, 1), pulse(MakrisBlackPulse::Type::C, 3)})
    expect_consistent(e, -0.2, e.end_time() + 0.5, {0.0, e.end_time()}, 1e-10, 1e-10);
}

// --- sine ----------------------------------------------------------------------------

TEST(Sine, FromRestDriftsAndPeriodicDoesNot) {
  SineExcitation::Params p;
  p.amplitude = 2.0;
  p.frequency = 2.0;
  const SineExcitation rest(p);
  const double w = 2.0 * pi * 2.0;
  EXPECT_EQ(rest.velocity(0.0), 0.0);
  EXPECT_EQ(rest.displacement(0.0), 0.0);
  // Velocity oscillates about A / omega, so after N cycles d = N T A / omega.
  EXPECT_NEAR(rest.displacement(3.0), 3.0 * 2.0 / w, 1e-12);
  p.initial_state = SineExcitation::Start::periodic;
  const SineExcitation periodic(p);
  EXPECT_NEAR(periodic.velocity(0.0), -2.0 / w, 1e-12);
  EXPECT_NEAR(periodic.displacement(3.0), 0.0, 1e-12);
  EXPECT_NEAR(periodic.displacement(0.125), -2.0 / (w * w), 1e-12);  // quarter period
}

TEST(Sine, CyclesPhaseAndStartStayConsistent) {
  SineExcitation::Params p;
  p.amplitude = 1.3;
  p.frequency = 1.7;
  p.start = 0.3;
  p.phase = 0.4;
  p.duration = 2.5 / 1.7;
  for (auto s : {SineExcitation::Start::rest, SineExcitation::Start::periodic}) {
    p.initial_state = s;
    const SineExcitation e(p);
    expect_consistent(e, 0.0, 3.0, {p.start, p.start + p.duration}, 1e-10, 1e-10);
    EXPECT_EQ(e.acceleration(p.start + p.duration + 1e-6), 0.0);
    EXPECT_NEAR(e.acceleration(p.start), 1.3 * std::sin(0.4), 1e-12);
  }
}

TEST(Sine, FromSceneKeys) {
  const auto e = build("excitation: {type: sine, amplitude: 0.5, period: 0.702, cycles: 3, start: 0.1, "
                       "initial_state: periodic}\n");
  const auto& s = dynamic_cast<const SineExcitation&>(*e);
  EXPECT_NEAR(s.params().frequency, 1.0 / 0.702, 1e-12);
  EXPECT_NEAR(s.params().duration, 3 * 0.702, 1e-12);
  EXPECT_EQ(e->acceleration(0.05), 0.0);
  EXPECT_NEAR(e->acceleration(0.1 + 0.702 / 4), 0.5, 1e-12);
  EXPECT_NEAR(e->displacement(0.1 + 3 * 0.702), e->displacement(0.1), 1e-12);  // whole cycles return
  EXPECT_NE(e->describe().find("periodic"), std::string::npos);
  EXPECT_NE(build_error("excitation: {type: sine, amplitude: 1, frequency: 2, duration: 1, cycles: 2}\n")
                .find("at most one"),
            std::string::npos);
  EXPECT_NE(build_error("excitation: {type: sine, amplitude: 1, frequency: 2, initial_state: moving}\n")
                .find("excitation.initial_state"),
            std::string::npos);
}

// --- sampled acceleration, splines, baseline --------------------------------------------

TEST(Sampled, ExactIntegralsOfPiecewiseLinearAcceleration) {
  const SampledExcitation e({0.0, 0.1, 0.25, 0.4}, {0.0, 2.0, -1.0, 0.5});
  EXPECT_NEAR(e.velocity(0.1), 0.1, 1e-15);          // triangle area
  EXPECT_NEAR(e.displacement(0.1), 20.0 * 0.001 / 6.0, 1e-15);  // a = 20 t: d = 20 t^3 / 6
  EXPECT_NEAR(e.acceleration(0.175), 0.5, 1e-15);
  expect_consistent(e, -0.1, 0.6, {0.0, 0.1, 0.25, 0.4}, 1e-12, 1e-12);
  // Coasts after the last sample.
  EXPECT_EQ(e.acceleration(0.5), 0.0);
  EXPECT_NEAR(e.displacement(0.6) - e.displacement(0.5), 0.1 * e.velocity(0.4), 1e-15);
}

TEST(Sampled, SplineReproducesADisplacementHistory) {
  // d = D sin(2 pi f t) over two whole cycles: a = 0 at both ends, as the
  // natural spline assumes.
  const double D = 0.01, f = 1.5, w = 2.0 * pi * f;
  std::vector<double> t, d;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(i * (2.0 / f) / 400);
    d.push_back(D * std::sin(w * t.back()));
  }
  double v0 = 0.0;
  const auto m = spline_acceleration(t, d, v0);
  const SampledExcitation e(t, m, v0, d.front());
  EXPECT_NEAR(v0, D * w, 1e-3 * D * w);
  for (std::size_t i = 0; i < t.size(); i += 7) EXPECT_NEAR(e.displacement(t[i]), d[i], 1e-12);
  for (double x : {0.21, 0.5, 0.77, 1.1}) {
    EXPECT_NEAR(e.acceleration(x), -D * w * w * std::sin(w * x), 2e-3 * D * w * w) << x;
    EXPECT_NEAR(e.velocity(x), D * w * std::cos(w * x), 1e-4 * D * w) << x;
  }
}

TEST(Sampled, BaselineRemovesDriftAndKeepsTheShape) {
  // True motion d = D sin^2(pi t / 10) sin(w t) starts and ends at rest and
  // oscillates about zero; the "record" is its exact acceleration plus an
  // offset of 0.02 m/s^2, whose double integral (0.01 t^2, 1 m after 10 s)
  // swamps the 1 cm motion.
  const double D = 0.01, k = pi / 10.0, w = 2.0 * pi;
  auto d_true = [&](double t) { return D * std::pow(std::sin(k * t), 2) * std::sin(w * t); };
  std::vector<double> t, a;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(0.01 * i);
    const double x = t.back();
    const double e = std::pow(std::sin(k * x), 2), e1 = k * std::sin(2.0 * k * x), e2 = 2.0 * k * k * std::cos(2.0 * k * x);
    a.push_back(D * (e2 * std::sin(w * x) + 2.0 * e1 * w * std::cos(w * x) - e * w * w * std::sin(w * x)) + 0.02);
  }
  const SampledExcitation raw(t, a);
  const SampledExcitation linear(t, baseline_correct(t, a, 2, false));
  const SampledExcitation rest(t, baseline_correct(t, a, 4, true));
  EXPECT_NEAR(raw.displacement(10.0), 1.0, 1e-3);
  for (double x : {0.5, 2.0, 5.0, 9.5}) {
    EXPECT_NEAR(linear.displacement(x), d_true(x), 5e-4) << x;
    EXPECT_NEAR(rest.displacement(x), d_true(x), 5e-4) << x;
  }
  EXPECT_NEAR(rest.velocity(10.0), 0.0, 1e-12);
  EXPECT_NEAR(rest.displacement(10.0), 0.0, 1e-12);
  // The correction found is the offset, give or take a little.
  for (std::size_t i = 0; i < t.size(); i += 50) {
    EXPECT_NEAR(linear.sample_accelerations()[i], a[i] - 0.02, 1e-4);
    EXPECT_NEAR(rest.sample_accelerations()[i], a[i] - 0.02, 1e-4);
  }
}

// --- AT2 reader and records ---------------------------------------------------------------

TEST(PeerAt2, ReadsElCentro) {
  ASSERT_TRUE(std::filesystem::exists(elcentro_path())) << "missing record " << elcentro_path();
  const SampledSignal s = read_peer_at2(elcentro_path());
  ASSERT_EQ(s.value.size(), 1559u);
  EXPECT_NEAR(s.time[1] - s.time[0], 0.02, 1e-15);
  EXPECT_NEAR(s.time.back(), 1558 * 0.02, 1e-12);
  std::size_t peak = 0;
  for (std::size_t i = 0; i < s.value.size(); ++i)
    if (std::abs(s.value[i]) > std::abs(s.value[peak])) peak = i;
  EXPECT_NEAR(std::abs(s.value[peak]) / standard_gravity, 0.3188, 5e-5);
  EXPECT_NEAR(s.time[peak], 2.02, 1e-12);
  EXPECT_NEAR(s.value[0], 0.00630 * standard_gravity, 1e-12);
  EXPECT_NEAR(s.value.back(), 0.0, 1e-12);
}

TEST(PeerAt2, ReadsTheOlderHeaderLayout) {
  const std::string path = write_file("old.at2",
                                      "PACIFIC ENGINEERING\nIMPERIAL VALLEY, 1940\nACCELERATION TIME HISTORY IN UNITS OF G\n"
                                      "    3    .0050    NPTS, DT\n  .1E-01 -.2E-01   .3E-01\n");
  const SampledSignal s = read_peer_at2(path);
  ASSERT_EQ(s.value.size(), 3u);
  EXPECT_NEAR(s.time[2], 0.01, 1e-15);
  EXPECT_NEAR(s.value[1], -0.02 * standard_gravity, 1e-15);
}

TEST(Record, ScaledToPgaWithBaselineAndConsistent) {
  const auto e = build(
      "excitation: {type: record, file: elcentro_1940_ns_peknold.at2, scale_to_pga: 1.57}\n",
      elcentro_dir());
  const auto& rec = dynamic_cast<const SampledExcitation&>(*e);
  EXPECT_NEAR(rec.peak_acceleration(), 1.57, 1e-12);
  EXPECT_NEAR(rec.peak_acceleration_time(), 2.02, 1e-12);
  EXPECT_NEAR(std::abs(e->acceleration(2.02)), 1.57, 1e-12);
  EXPECT_EQ(e->velocity(0.0), 0.0);
  EXPECT_EQ(e->displacement(0.0), 0.0);
  // Simpson is exact for the quadratic velocity and cubic displacement on
  // each sample interval, so the break points are the samples themselves.
  expect_consistent(*e, 0.0, 32.0, rec.sample_times(), 1e-12, 1e-12, 2);
  EXPECT_NE(e->describe().find("PGA 1.57"), std::string::npos) << e->describe();
}

TEST(Record, BaselineChoicesOnElCentro) {
  const std::string base = "excitation: {type: record, file: elcentro_1940_ns_peknold.at2, scale_to_pga: 1.57, ";
  const auto none = build(base + "baseline: none}\n", elcentro_dir());
  const auto free = build(base + "baseline: polynomial, baseline_order: 3, baseline_end: free}\n", elcentro_dir());
  const auto rest = build(base + "baseline: polynomial, baseline_order: 5, baseline_end: rest}\n", elcentro_dir());
  const auto dflt = build(base + "}\n", elcentro_dir());  // polynomial, order 3, ends at rest
  const double t_end = 1558 * 0.02;
  // The raw double integral ends 12 mm off and keeps moving after the record
  // (measured: -12.3 mm); the free cubic fit leaves less offset but a final
  // velocity; the constrained fits end at rest where they started.
  EXPECT_NEAR(none->displacement(t_end), -0.0123, 5e-4);
  EXPECT_LT(std::abs(free->displacement(t_end)), 0.2 * std::abs(none->displacement(t_end)));
  EXPECT_GT(std::abs(free->velocity(t_end)), 1e-3);
  for (const auto* e : {rest.get(), dflt.get()}) {
    EXPECT_NEAR(e->velocity(t_end), 0.0, 1e-10) << e->describe();
    EXPECT_NEAR(e->displacement(t_end), 0.0, 1e-10) << e->describe();
    EXPECT_NEAR(e->displacement(t_end + 5.0), 0.0, 1e-9) << e->describe();
  }
  // The correction leaves the strong-motion part alone: peak ground
  // displacement 107 mm at 2.6 s for the record scaled to 1.57 m/s^2 (Chopra's
  // 0.213 m for the unscaled record, times 1.57 / 3.127, is 0.107 m).
  double pgd = 0.0, pgv = 0.0;
  for (double t = 0.0; t < t_end; t += 0.001) {
    pgd = std::max(pgd, std::abs(dflt->displacement(t)));
    pgv = std::max(pgv, std::abs(dflt->velocity(t)));
  }
  EXPECT_NEAR(pgd, 0.107, 0.002);
  EXPECT_NEAR(pgv, 0.182, 0.001);  // at 1.57 s
  EXPECT_NEAR(std::abs(none->displacement(2.6)), std::abs(dflt->displacement(2.6)), 0.002);
}

TEST(Record, WindowDelayAndResampling) {
  const std::string base = "excitation: {type: record, file: elcentro_1940_ns_peknold.at2, baseline: none, ";
  const auto full = build(base + "scale: 2.0}\n", elcentro_dir());
  const auto cut = build(base + "scale: 2.0, start: 1.0, end: 6.0, delay: 0.5}\n", elcentro_dir());
  EXPECT_NEAR(cut->acceleration(0.5 + 1.02), full->acceleration(2.02), 1e-12);
  EXPECT_EQ(cut->acceleration(0.4), 0.0);
  EXPECT_EQ(cut->velocity(0.5), 0.0);  // the window starts at rest
  EXPECT_EQ(cut->acceleration(0.5 + 5.01), 0.0);
  const auto& c = dynamic_cast<const SampledExcitation&>(*cut);
  EXPECT_NEAR(c.sample_times().back(), 5.5, 1e-12);

  const auto fine = build(base + "dt: 0.01}\n", elcentro_dir());
  const auto coarse = build(base + "dt: 0.04}\n", elcentro_dir());
  const auto& f = dynamic_cast<const SampledExcitation&>(*fine);
  const auto& k = dynamic_cast<const SampledExcitation&>(*coarse);
  EXPECT_EQ(f.sample_times().size(), 2 * 1558u + 1);
  EXPECT_EQ(k.sample_times().size(), 1558u / 2 + 1);
  // Refining by interpolation keeps the peak; coarsening averages it down.
  EXPECT_NEAR(f.peak_acceleration(), 0.3188 * standard_gravity, 1e-3);
  EXPECT_LT(k.peak_acceleration(), f.peak_acceleration());
  EXPECT_NEAR(k.peak_acceleration(), 2.684, 1e-3);  // docs/excitations.md quotes it
  expect_consistent(*coarse, 0.0, 31.2, k.sample_times(), 1e-12, 1e-12, 2);
}

// --- two-column tables ---------------------------------------------------------------

TEST(Table, AccelerationInGAndDisplacementInMm) {
  std::string acc = "# time  acceleration (g)\n";
  std::string disp = "# time, displacement (mm)\n";
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.01 * i;
    acc += std::to_string(t) + " " + std::to_string(0.1 * std::sin(pi * t)) + "\n";
    disp += std::to_string(t) + ", " + std::to_string(5.0 * std::sin(pi * t)) + "\n";
  }
  const std::string acc_file = write_file("acc.txt", acc);
  const std::string disp_file = write_file("disp.txt", disp);
  const auto a = build("excitation: {type: table, file: " + acc_file +
                       ", quantity: acceleration, units: g, baseline: none}\n");
  EXPECT_NEAR(a->acceleration(0.5), 0.1 * standard_gravity, 1e-6);
  expect_consistent(*a, 0.0, 2.5, {2.0}, 1e-9, 1e-9);
  const auto d = build("excitation: {type: table, file: disp.txt, quantity: displacement, units: mm}\n",
                       std::filesystem::path(disp_file).parent_path().string());
  EXPECT_NEAR(d->displacement(0.5), 0.005, 1e-8);
  EXPECT_NEAR(d->velocity(1.0), -0.005 * pi, 1e-5);
  EXPECT_NEAR(d->acceleration(0.5), -0.005 * pi * pi, 1e-4);
  expect_consistent(*d, -0.5, 2.5, {0.0, 2.0}, 1e-9, 1e-9);
  // Smoothing, then scaling to a PGA (linear in the table).
  const auto s = build("excitation: {type: table, file: " + disp_file +
                       ", quantity: displacement, units: mm, smoothing: 0.05, scale_to_pga: 1.0}\n");
  EXPECT_NEAR(dynamic_cast<const SampledExcitation&>(*s).peak_acceleration(), 1.0, 1e-12);
}

// --- malformed inputs ------------------------------------------------------------------

TEST(MalformedRecord, EachIsOneInputErrorNamingFileLineAndKey) {
  struct Case {
    std::string name, text, line, what;
  };
  const std::vector<Case> cases = {
      {"bad_header.at2", "T\nD\nThe units are (g)\nNPTS 5 DT .01\n1 2 3 4 5\n", ":4:", "NPTS="},
      {"short.at2", std::string(at2_header) + "0.1 0.2 0.3\n0.4\n", ":6:", "found 4 values"},
      {"long.at2", std::string(at2_header) + "0.1 0.2 0.3\n0.4 0.5 0.6\n", ":6:", "more values than NPTS"},
      {"text.at2", std::string(at2_header) + "0.1 0.2\n0.3 abc 0.5\n", ":6:", "'abc' is not a number"},
      {"units.at2", "T\nD\nUNITS: cm/s/s\nNPTS=     2, DT= .01000 SEC\n1 2\n", ":3:", "units line"},
      {"truncated.at2", "T\nD\n", ":2:", "four header lines"},
      // A count the file cannot hold is refused before anything is allocated for it.
      {"npts_huge.at2", "T\nD\nThe units are (g)\nNPTS= 1000000000, DT= .01 SEC\n1 2\n", ":4:",
       "NPTS = 1000000000: a file of 56 bytes cannot hold that many values"},
      {"npts_overflow.at2", "T\nD\nThe units are (g)\nNPTS= 99999999999999999999, DT= .01 SEC\n1 2\n", ":4:",
       "NPTS = 99999999999999999999: a file of"},
  };
  for (const auto& c : cases) {
    const std::string path = write_file(c.name, c.text);
    const std::string msg = build_error("excitation:\n  type: record\n  file: " + c.name + "\n",
                                        std::filesystem::path(path).parent_path().string());
    EXPECT_NE(msg.find(path + c.line), std::string::npos) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << c.name << ": " << msg;
    EXPECT_NE(msg.find("excitation.file"), std::string::npos) << c.name << ": " << msg;
    EXPECT_NE(msg.find("scene.yaml:3"), std::string::npos) << c.name << ": " << msg;
  }
  const std::string missing = build_error("excitation: {type: record, file: nowhere.at2}\n", "/tmp");
  EXPECT_NE(missing.find("/tmp/nowhere.at2: no such file"), std::string::npos) << missing;
  EXPECT_NE(missing.find("excitation.file"), std::string::npos) << missing;
}

TEST(MalformedTable, ColumnsOrderAndCount) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"0 0\n0.1 1 2\n", ":2: expected two columns"},
      {"0 0\n0.1 1\n0.1 2\n", ":3: time 0.1 s does not increase"},
      {"0 0\n0.1 1e\n", ":2: '1e' is not a number"},
      {"# only one row\n0 0\n", "at least 2 rows"},
      {"0 0\n0.1 nan\n", "'nan' is not a number"},
  };
  int k = 0;
  for (const auto& [text, what] : cases) {
    const std::string path = write_file("bad" + std::to_string(k++) + ".txt", text);
    const std::string msg = build_error("excitation: {type: table, file: " + path + ", quantity: acceleration}\n");
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_NE(msg.find("excitation.file"), std::string::npos) << msg;
  }
}

TEST(ExcitationConfig, RejectsBadKeysAndValues) {
  EXPECT_NE(build_error("excitation: {type: sine, amplitude: 1, period: 1, frequency: 1}\n").find("exactly one"),
            std::string::npos);
  EXPECT_NE(build_error("excitation: {type: sine, amplitude: 1}\n").find("exactly one"), std::string::npos);
  EXPECT_NE(build_error("excitation: {type: sine, amplitude: 1, period: -1}\n").find("out of range"),
            std::string::npos);
  EXPECT_NE(build_error("excitation: {type: pulse_c, amplitude: 1.57, period: 0.6, n: 0}\n").find("excitation.n"),
            std::string::npos);
  EXPECT_NE(build_error("excitation: {type: pulse_a, amplitude: 1.57, period: 0.6, n: 2}\n").find("n"),
            std::string::npos);  // n belongs to pulse_c only: unknown key
  EXPECT_NE(build_error("excitation: {type: pulse_b, amplitud: 1.57, period: 0.6}\n").find("amplitude"),
            std::string::npos);
  EXPECT_NE(build_error("excitation: {type: pulse_a, amplitude: .inf, period: 0.6}\n").find("excitation.amplitude"),
            std::string::npos);
  EXPECT_NE(build_error("excitation: {type: shake, amplitude: 1}\n").find("excitation.type"), std::string::npos);
  const std::string rec = "excitation: {type: record, file: elcentro_1940_ns_peknold.at2, ";
  EXPECT_NE(build_error(rec + "scale: 2, scale_to_pga: 1.57}\n", elcentro_dir()).find("at most one"),
            std::string::npos);
  EXPECT_NE(build_error(rec + "start: 5, end: 4}\n", elcentro_dir()).find("excitation.end"), std::string::npos);
  EXPECT_NE(build_error(rec + "end: 40}\n", elcentro_dir()).find("out of range"), std::string::npos);
  EXPECT_NE(build_error(rec + "baseline_order: 2, baseline_end: rest}\n", elcentro_dir()).find("baseline_order"),
            std::string::npos);
  EXPECT_EQ(build_error(rec + "baseline_order: 2}\n", elcentro_dir()), "");  // defaults to a free end
  EXPECT_NE(build_error(rec + "start: 1.0, end: 1.1, baseline_order: 5}\n", elcentro_dir()).find("needs at least 10"),
            std::string::npos);
  EXPECT_NE(build_error(rec + "smoothing: 0.1}\n", elcentro_dir()).find("smoothing"), std::string::npos);
  // Resampling to more samples than the memory limit holds names the step.
  const std::string fine = build_error(rec + "dt: 1.0e-13}\n", elcentro_dir());
  EXPECT_NE(fine.find("excitation.dt"), std::string::npos) << fine;
  EXPECT_NE(fine.find("needs an estimated"), std::string::npos) << fine;
  EXPECT_EQ(build_error("excitation: {type: pulse_c, amplitude: 1.57, period: 0.6, n: 2, start: 0.1}\n"), "");
}

}  // namespace
