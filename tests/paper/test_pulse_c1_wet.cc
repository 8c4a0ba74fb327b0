// Validation: the paper's experiment (Demir 2020, section 3.1, pulse C1 on the
// submerged rubber plate), run coarse through the seiche command.
//
// One run of configs/paper/pulse_c1_wet.yaml at dx = 3 mm for 1 s (about 3 300
// particles instead of 13 200 at the paper's 1.5 mm; the coarse lattice is the
// price of the CI budget, docs/reproduction.md gives its error), then
//  1. regression: the tip history against reference/pulse_c1_wet_dx3mm_1s.csv,
//     written by an earlier run of the same scene (the file's header names the
//     command that regenerates it);
//  2. convergence: the coarse run's peak |tip x| against the full-resolution
//     (dx = 1.5 mm) result, within the coarse-grid error that the
//     dx = 3 / 2 / 1.5 mm table of docs/reproduction.md measured.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../app/cli_harness.h"
#include "seiche/core/analysis.h"

using seiche::analysis::interpolate;

using namespace seiche_test;

namespace {

// --- numbers measured for docs/reproduction.md (see the commands there) ---
// Regression tolerance on the tip history, relative to the reference's peak
// |tip x|, compared up to kRegressionUntil. Runs of one binary are
// bit-identical for one thread count. A change of the SPH sums' order alone
// (the symmetric pair pass of de3a2b9, same physics) kept the history to
// 4e-17 m up to 0.05 s; a discrete event before 0.1 s (a pair, image or wall
// reflection switching on a round-off) then made it 2.6e-6 m, growing to
// 0.82 % of the peak by 0.45 s and 8.6 % by 0.6 s (docs/reproduction.md,
// section 8). Up to 0.45 s (the first two swings), 2 % leaves room for such
// round-off while a change of method or parameters (dx 3 -> 2 mm moves the
// first peak by 3 %, alpha 1 -> 0.1 by more) fails.
constexpr double kRegressionUntil = 0.45;  // s
constexpr double kRegressionTol = 0.02;
// The largest |tip x| up to kCompareUntil (the pulse's first peak, 0.16 s)
// at the paper's dx = 1.5 mm, and the tolerance for the 3 mm run. With the
// paper's mass-proportional damping (docs/reproduction.md, sections 4.5 and
// 7) the first peak is 12.97 / 13.34 / 13.45 mm at 3 / 2 / 1.5 mm (git
// 3ba0bfe, 2 s runs): a coarse-grid error of 0.48 mm; the tolerance is 1.0 mm.
constexpr double kCompareUntil = 0.3;             // s
constexpr double kFullResolutionPeak = 0.013449;  // m
constexpr double kCoarsePeakTol = 0.0010;         // m

struct Series {
  std::vector<double> t, x, y;
};

std::vector<double> read_dataset(hid_t file, const std::string& name) {
  std::vector<double> v;
  const hid_t set = H5Dopen2(file, ("/timeseries/" + name).c_str(), H5P_DEFAULT);
  if (set < 0) return v;
  const hid_t space = H5Dget_space(set);
  v.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  if (!v.empty()) H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(set);
  return v;
}

Series read_run(const std::string& h5) {
  Series s;
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return s;
  s.t = read_dataset(f, "time");
  s.x = read_dataset(f, "tip_displacement_x");
  s.y = read_dataset(f, "tip_displacement_y");
  H5Fclose(f);
  return s;
}

// Rows "time,tip_x,tip_y"; '#' lines are comments.
Series read_reference(const std::string& path) {
  Series s;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    double t, x, y;
    if (row >> t >> x >> y) {
      s.t.push_back(t);
      s.x.push_back(x);
      s.y.push_back(y);
    }
  }
  return s;
}

double peak_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double a : v) m = std::max(m, std::abs(a));
  return m;
}

}  // namespace

// One test, one run: ctest starts every TEST in its own process, so three
// tests sharing a fixture would run the 1 s simulation three times.
TEST(PaperPulseC1Wet, CoarseRunMatchesReferenceAndFullResolutionPeak) {
  const auto dir = scratch("paper_pulse_c1_wet");
  const auto out = dir / "out";
  // The command of docs/reproduction.md, "The validation test".
  const Result r = run_seiche("run " SEICHE_SOURCE_DIR "/configs/paper/pulse_c1_wet.yaml --output '" + out.string() +
                                  "' --set fluid.dx=0.003 --set time.end=1.0 --set fluid.threads=1"
                                  " --set output.snapshot_interval=0 --quiet",
                              dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const Series run = read_run((out / "run.h5").string());
  std::filesystem::remove_all(dir);
  ASSERT_GT(run.t.size(), 100u);
  EXPECT_NEAR(run.t.back(), 1.0, 1e-9);
  ASSERT_EQ(run.x.size(), run.t.size());
  ASSERT_EQ(run.y.size(), run.t.size());

  {
    SCOPED_TRACE("regression against the stored reference");
    const Series ref = read_reference(SEICHE_SOURCE_DIR "/tests/paper/reference/pulse_c1_wet_dx3mm_1s.csv");
    ASSERT_GT(ref.t.size(), 50u) << "reference file missing or empty";
    const double scale = peak_abs(ref.x);
    ASSERT_GT(scale, 1e-3) << "the reference plate barely moved: wrong reference";
    double worst = 0.0, worst_t = 0.0;
    for (std::size_t k = 0; k < ref.t.size() && ref.t[k] <= kRegressionUntil; ++k) {
      const double dx = std::abs(interpolate(run.t, run.x, ref.t[k]) - ref.x[k]);
      const double dy = std::abs(interpolate(run.t, run.y, ref.t[k]) - ref.y[k]);
      if (std::max(dx, dy) > worst) worst = std::max(dx, dy), worst_t = ref.t[k];
    }
    EXPECT_LE(worst, kRegressionTol * scale)
        << "largest difference " << worst << " m at t = " << worst_t << " s (reference peak " << scale << " m)";
  }
  {
    SCOPED_TRACE("first peak against the full-resolution run");
    double peak = 0.0;
    for (std::size_t k = 0; k < run.t.size() && run.t[k] <= kCompareUntil; ++k)
      peak = std::max(peak, std::abs(run.x[k]));
    EXPECT_NEAR(peak, kFullResolutionPeak, kCoarsePeakTol)
        << "dx = 3 mm: largest |tip x| up to " << kCompareUntil << " s is " << peak << " m; dx = 1.5 mm gives "
        << kFullResolutionPeak << " m";
  }
}
