// Speed of seiche::analysis on run-sized signals and of evaluating
// excitations, printed as a table. A 2 s run at dt = 1.6e-5 s records
// 125 000 rows; the signal here is a decaying sine with sample-to-sample noise
// (many tiny local maxima, the worst case for peak prominence).
//   bench_core_analysis [n_samples]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <vector>

#include "seiche/core/analysis.h"
#include "seiche/core/excitations.h"

namespace {

double seconds(const std::function<void()>& f, int repeat) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeat; ++r) f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeat;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace seiche;
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 125000;
  const double pi = 3.14159265358979323846;
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 1e-5);
  std::vector<double> t(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = 2.0 * static_cast<double>(i) / static_cast<double>(n - 1);
    y[i] = 0.03 * std::exp(-0.5 * t[i]) * std::sin(2.0 * pi * t[i] / 0.568) + noise(rng);
  }
  analysis::PeakOptions opt;
  opt.min_prominence = 1e-3;
  std::size_t n_peaks = 0;
  std::printf("%-44s %12s\n", "operation (n = samples)", "time (ms)");
  std::printf("%-44s %12.3f\n", "find_peaks, all local maxima",
              1e3 * seconds([&] { n_peaks = analysis::find_peaks(t, y).size(); }, 5));
  std::printf("%-44s %12.3f\n", "find_peaks, prominence >= 1 mm",
              1e3 * seconds([&] { analysis::find_peaks(t, y, opt); }, 5));
  std::printf("%-44s %12.3f\n", "damping_ratio_log_decrement",
              1e3 * seconds([&] { analysis::damping_ratio_log_decrement(t, y, 0.0, opt); }, 5));
  std::printf("%-44s %12.3f\n", "dominant_frequency_crossings",
              1e3 * seconds([&] { analysis::dominant_frequency_crossings(t, y); }, 5));
  std::printf("%-44s %12.3f\n", "dominant_frequency_dft",
              1e3 * seconds([&] { analysis::dominant_frequency_dft(t, y); }, 3));
  std::printf("%-44s %12.3f\n", "mean_over_window",
              1e3 * seconds([&] { analysis::mean_over_window(t, y, 0.1, 1.9); }, 5));
  std::printf("(n = %zu samples, %zu raw local maxima)\n\n", n, n_peaks);

  // Excitation evaluation: the time loop calls acceleration() once a step and
  // the three series once a recorded row.
  MakrisBlackPulse::Params pp;
  pp.type = MakrisBlackPulse::Type::C;
  const MakrisBlackPulse pulse(pp);
  std::vector<double> rt, ra;
  for (int i = 0; i < 1559; ++i) {
    rt.push_back(0.02 * i);
    ra.push_back(std::sin(0.37 * i));
  }
  const SampledExcitation record(rt, ra);
  double sink = 0.0;
  const int calls = 1000000;
  auto per_call = [&](const Excitation& e) {
    return 1e9 * seconds([&] {
      for (int i = 0; i < calls; ++i) {
        const double tt = 31.0 * i / calls;
        sink += e.acceleration(tt) + e.velocity(tt) + e.displacement(tt);
      }
    }, 1) / calls;
  };
  std::printf("%-44s %12s\n", "excitation: a + v + d per call", "time (ns)");
  std::printf("%-44s %12.1f\n", "Makris-Black C1", per_call(pulse));
  std::printf("%-44s %12.1f\n", "record, 1559 samples", per_call(record));
  std::printf("(checksum %g)\n", sink);
  return 0;
}
