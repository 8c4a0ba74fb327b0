// Signal analysis on synthetic damped sines with known period and damping ratio.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "seiche/core/analysis.h"
#include "seiche/core/errors.h"

namespace {

using namespace seiche::analysis;
constexpr double pi = 3.14159265358979323846;

struct Signal {
  std::vector<double> t, y;
};

// Free vibration y = A exp(-zeta wn t) cos(wd t) + offset, with wd = wn sqrt(1 - zeta^2).
Signal damped(double period_d, double zeta, double dt, double t_end, double offset = 0.0, double amp = 1.0) {
  Signal s;
  const double wd = 2.0 * pi / period_d, wn = wd / std::sqrt(1.0 - zeta * zeta);
  for (double t = 0.0; t <= t_end + 1e-12; t += dt) {
    s.t.push_back(t);
    s.y.push_back(amp * std::exp(-zeta * wn * t) * std::cos(wd * t) + offset);
  }
  return s;
}

TEST(Peaks, DampedSinePeaksAtKnownTimes) {
  const double T = 0.114, zeta = 0.08;
  const Signal s = damped(T, zeta, 1e-3, 1.0);
  PeakOptions opt;
  opt.min_prominence = 1e-3;
  const auto p = find_peaks(s.t, s.y, opt);
  ASSERT_GE(p.size(), 6u);
  // Maxima of exp(-a t) cos(wd t) are at wd t = 2 pi k - atan(a / wd), k >= 1
  // (t = 0 is the first sample and never a peak).
  const double wd = 2.0 * pi / T, a = zeta * wd / std::sqrt(1.0 - zeta * zeta);
  for (std::size_t k = 0; k < 5; ++k) {
    const double expect_t = (2.0 * pi * (k + 1) - std::atan(a / wd)) / wd;
    EXPECT_NEAR(p[k].time, expect_t, 2e-5) << k;
    EXPECT_NEAR(p[k].value, std::exp(-a * expect_t) * std::cos(wd * expect_t), 1e-5) << k;
  }
  opt.maxima = false;
  const auto m = find_peaks(s.t, s.y, opt);
  ASSERT_GE(m.size(), 5u);
  EXPECT_LT(m[0].value, 0.0);
  EXPECT_NEAR(m[0].time, (pi - std::atan(a / wd)) / wd, 2e-5);
}

TEST(Peaks, ProminenceAndSeparationRejectRipple) {
  Signal s;
  for (int i = 0; i <= 4000; ++i) {
    const double t = i * 1e-3;
    s.t.push_back(t);
    s.y.push_back(std::sin(2.0 * pi * t) + 0.01 * std::sin(2.0 * pi * 40.0 * t));
  }
  EXPECT_GT(find_peaks(s.t, s.y).size(), 20u);  // every ripple
  PeakOptions opt;
  opt.min_prominence = 0.5;
  EXPECT_EQ(find_peaks(s.t, s.y, opt).size(), 4u);
  PeakOptions sep;
  sep.min_separation = 0.9;  // below the main period of 1 s
  const auto p = find_peaks(s.t, s.y, sep);
  ASSERT_EQ(p.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(p[k].time, 0.25 + k, 0.01);
  // The main peaks' prominence is about the full swing of 2.
  EXPECT_NEAR(find_peaks(s.t, s.y, opt)[1].prominence, 2.0, 0.05);
}

TEST(Peaks, PlateauCountsOnceAndEndsAreNotPeaks) {
  const std::vector<double> t = {0, 1, 2, 3, 4, 5, 6};
  const std::vector<double> y = {5, 1, 3, 3, 3, 1, 7};
  const auto p = find_peaks(t, y);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].index, 3u);
  EXPECT_DOUBLE_EQ(p[0].value, 3.0);
  EXPECT_DOUBLE_EQ(p[0].prominence, 2.0);
}

// Prominence by the definition, walking out from each peak: the reference
// for the O(n) stack version.
std::vector<double> brute_prominences(const std::vector<double>& y) {
  std::vector<double> out;
  std::size_t i = 1;
  while (i + 1 < y.size()) {
    if (!(y[i] > y[i - 1])) { ++i; continue; }
    std::size_t j = i;
    while (j + 1 < y.size() && y[j + 1] == y[i]) ++j;
    if (j + 1 < y.size() && y[j + 1] < y[i]) {
      double lb = y[i], rb = y[i];
      for (std::size_t k = i; k-- > 0 && y[k] <= y[i];) lb = std::min(lb, y[k]);
      for (std::size_t k = j + 1; k < y.size() && y[k] <= y[i]; ++k) rb = std::min(rb, y[k]);
      out.push_back(y[i] - std::max(lb, rb));
    }
    i = j + 1;
  }
  return out;
}

TEST(Peaks, ProminenceMatchesTheDefinitionOnRandomSignals) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Signal s;
    double walk = 0.0;
    for (int i = 0; i < 500; ++i) {
      walk += u(rng);
      s.t.push_back(i);
      s.y.push_back(std::round(4.0 * walk) / 4.0);  // rounding makes plateaus and ties
    }
    PeakOptions raw;
    raw.refine = false;
    const auto p = find_peaks(s.t, s.y, raw);
    const auto ref = brute_prominences(s.y);
    ASSERT_EQ(p.size(), ref.size());
    for (std::size_t k = 0; k < p.size(); ++k) EXPECT_DOUBLE_EQ(p[k].prominence, ref[k]) << trial << " " << k;
  }
}

TEST(Period, FromCrossingsAndPeaks) {
  const double T = 0.568, zeta = 0.05;
  const Signal s = damped(T, zeta, 2e-3, 3.0, 0.02);
  const auto pc = first_period_from_crossings(s.t, s.y, 0.02);
  ASSERT_TRUE(pc.has_value());
  EXPECT_NEAR(*pc, T, 5e-4);
  PeakOptions opt;
  opt.min_prominence = 0.01;
  const auto pp = first_period_from_peaks(s.t, s.y, opt);
  ASSERT_TRUE(pp.has_value());
  EXPECT_NEAR(*pp, T, 1e-4);  // successive maxima of a damped cosine are exactly Td apart
  const auto fz = dominant_frequency_crossings(s.t, s.y, 0.02);
  ASSERT_TRUE(fz.has_value());
  EXPECT_NEAR(*fz, 1.0 / T, 2e-3);
  // Not enough signal: no made-up answer.
  const Signal short_s = damped(T, zeta, 2e-3, 0.3);
  EXPECT_FALSE(first_period_from_crossings(short_s.t, short_s.y).has_value());
}

TEST(Period, HysteresisIgnoresNoiseAtTheLevel) {
  // A sloshing-like signal (T = 0.702 s) with sample-to-sample noise of 1 mm
  // around its 10 cm mean, recorded every 1e-4 s.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
  Signal s;
  for (int i = 0; i <= 30000; ++i) {
    s.t.push_back(i * 1e-4);
    s.y.push_back(0.1 + 0.01 * std::sin(2.0 * pi * s.t.back() / 0.702) + noise(rng));
  }
  EXPECT_GT(level_crossings(s.t, s.y, 0.1, Crossing::up).size(), 20u);  // chatter
  const auto c = level_crossings(s.t, s.y, 0.1, Crossing::up, 3e-3);
  EXPECT_EQ(c.size(), 4u);  // t = 0 is not a crossing: the signal starts on the level
  const auto f = dominant_frequency_crossings(s.t, s.y, 0.1, 3e-3);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(*f, 1.0 / 0.702, 0.01);
  const auto p = first_period_from_crossings(s.t, s.y, 0.1, 3e-3);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(*p, 0.702, 0.005);
}

TEST(Damping, LogDecrementRecoversZeta) {
  for (double zeta : {0.01, 0.08, 0.2}) {
    const Signal s = damped(0.114, zeta, 2e-4, 1.0, -0.003, 0.01);
    const auto z = damping_ratio_log_decrement(s.t, s.y, -0.003);
    ASSERT_TRUE(z.has_value());
    EXPECT_NEAR(*z, zeta, 0.01 * zeta + 2e-4) << zeta;
    const auto z2 = damping_ratio_log_decrement(s.t, s.y, -0.003, {}, 1);
    ASSERT_TRUE(z2.has_value());
    EXPECT_NEAR(*z2, zeta, 0.01 * zeta + 2e-4) << zeta;
  }
  const Signal flat = {{0, 1, 2}, {0, 0, 0}};
  EXPECT_FALSE(damping_ratio_log_decrement(flat.t, flat.y).has_value());
}

TEST(Frequency, DftPeakWithRefinement) {
  // Two tones; the band picks one. 5.613 Hz is the plate's first frequency.
  Signal s;
  for (int i = 0; i < 3000; ++i) {
    const double t = i * 1e-3;
    s.t.push_back(t);
    s.y.push_back(std::sin(2.0 * pi * 5.613 * t) + 0.3 * std::sin(2.0 * pi * 35.18 * t + 0.3) + 0.5);
  }
  const auto f1 = dominant_frequency_dft(s.t, s.y);
  ASSERT_TRUE(f1.has_value());
  EXPECT_NEAR(*f1, 5.613, 0.005);  // bins are 0.083 Hz apart (4x zero padding of 3 s)
  const auto f2 = dominant_frequency_dft(s.t, s.y, 20.0, 60.0);
  ASSERT_TRUE(f2.has_value());
  EXPECT_NEAR(*f2, 35.18, 0.005);
  const Signal d = damped(0.702, 0.02, 5e-3, 10.0);
  const auto fd = dominant_frequency_dft(d.t, d.y);
  ASSERT_TRUE(fd.has_value());
  EXPECT_NEAR(*fd, 1.0 / 0.702, 0.01);
  const Signal tiny = {{0, 1, 2, 3, 4}, {0, 1, 0, -1, 0}};
  EXPECT_FALSE(dominant_frequency_dft(tiny.t, tiny.y).has_value());
}

// A sloshing-like record (the paper tank's first mode, 1.4253 Hz, decaying at
// 3 % of critical about a 10 cm level that drifts 0.1 mm over the record), 3 s
// at 2.5 ms: 4.3 cycles, so the last one is incomplete.
Signal sloshing_record(double noise) {
  const double f = 1.4253, zeta = 0.03, wd = 2.0 * pi * f, sigma = zeta * wd / std::sqrt(1.0 - zeta * zeta);
  // Uniform noise in [-noise, noise] from mt19937's raw output, which the
  // standard fixes (a distribution's numbers differ between libraries).
  std::mt19937 rng(7);
  const auto u = [&] { return noise * (2.0 * static_cast<double>(rng()) / 4294967295.0 - 1.0); };
  Signal s;
  for (int i = 0; i <= 1200; ++i) {
    const double t = 0.1 + 2.5e-3 * i;
    s.t.push_back(t);
    s.y.push_back(0.1 + 1e-4 * (t - 0.1) / 3.0 + 3e-3 * std::exp(-sigma * (t - 0.1)) * std::cos(wd * t + 0.4) + u());
  }
  return s;
}

TEST(Frequency, DampedSineFitRecoversTheMode) {
  const Signal s = sloshing_record(0.0);
  const auto fit = fit_damped_sine(s.t, s.y, 1.40);  // a guess 1.8 % off
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(fit->frequency, 1.4253, 1e-7);
  EXPECT_NEAR(fit->damping_ratio, 0.03, 1e-7);
  EXPECT_NEAR(fit->amplitude, 3e-3, 1e-9);
  EXPECT_LT(fit->relative_residual, 1e-6);
  // The mean crossings about the record's mean are 0.33 % off on this
  // noise-free record (the drift and the decaying last cycle).
  const auto fc = dominant_frequency_crossings(s.t, s.y, mean_over_window(s.t, s.y, s.t.front(), s.t.back()));
  ASSERT_TRUE(fc.has_value());
  EXPECT_GT(std::abs(*fc / 1.4253 - 1.0), 2e-3);
  // With sample noise of 3 % of the amplitude the fit stays within 0.05 %
  // (its standard error here is about 0.015 %).
  const Signal n = sloshing_record(1e-4);
  const auto fn = fit_damped_sine(n.t, n.y, 1.40);
  ASSERT_TRUE(fn.has_value());
  EXPECT_NEAR(fn->frequency, 1.4253, 5e-4 * 1.4253);
  EXPECT_NEAR(fn->damping_ratio, 0.03, 3e-3);
  // Noise alone is no mode: the level with the same noise and no oscillation.
  Signal flat = sloshing_record(1e-4);
  for (std::size_t i = 0; i < flat.y.size(); ++i) flat.y[i] -= s.y[i] - 0.1;
  EXPECT_FALSE(fit_damped_sine(flat.t, flat.y, 1.40).has_value());
  const Signal tiny = {{0, 1, 2, 3, 4}, {0, 1, 0, -1, 0}};
  EXPECT_FALSE(fit_damped_sine(tiny.t, tiny.y, 0.25).has_value());
}

TEST(Mean, OverWindowIsExactForPiecewiseLinear) {
  const std::vector<double> t = {0.0, 1.0, 2.0, 4.0};
  const std::vector<double> y = {0.0, 2.0, 2.0, -2.0};
  EXPECT_DOUBLE_EQ(mean_over_window(t, y, 0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(mean_over_window(t, y, 0.5, 1.5), 1.75);  // 0.5 * 1.5 + 0.5 * 2
  EXPECT_NEAR(mean_over_window(t, y, 2.0, 4.0), 0.0, 1e-15);
  const Signal s = damped(0.5, 0.0, 1e-3, 2.0, 0.7);
  EXPECT_NEAR(mean_over_window(s.t, s.y, 0.0, s.t.back()), 0.7, 1e-6);
  EXPECT_THROW(mean_over_window(t, y, -1.0, 1.0), seiche::RunError);
  EXPECT_THROW(mean_over_window(t, y, 1.0, 1.0), seiche::RunError);
}

TEST(Input, MismatchedOrUnsortedSamplesThrow) {
  EXPECT_THROW(find_peaks({0, 1, 2}, {0, 1}), seiche::RunError);
  EXPECT_THROW(level_crossings({0, 2, 1}, {0, 1, 0}), seiche::RunError);
  EXPECT_EQ(level_crossings({0, 1, 2, 3}, {-1, 0, 1, -1}, 0.0, Crossing::both),
            (std::vector<double>{1.0, 2.5}));
  EXPECT_TRUE(level_crossings({0, 1, 2}, {-1, 0, -1}).empty());  // a touch is no crossing
  EXPECT_NEAR(level_crossings({0, 1}, {-1, 3}, 0.0, Crossing::up)[0], 0.25, 1e-15);
  EXPECT_TRUE(level_crossings({0, 1}, {-1, 3}, 0.0, Crossing::down).empty());
}

}  // namespace
