// Small measurements on sampled signals (tip displacement, water level,
// excitation), used by models' `finish()` and by the reports.
//
// Every function takes the sample times `t` (s, strictly increasing) and
// values `y` (any unit) of the same size; a size mismatch or non-increasing
// times throw RunError. Functions that need a feature the signal may lack
// (two crossings, two peaks) return std::nullopt instead of a made-up number.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace seiche::analysis {

struct Peak {
  std::size_t index = 0;  ///< sample index of the discrete extremum
  double time = 0.0;      ///< s, refined by the parabola through the 3 samples around it
  double value = 0.0;     ///< refined value (same unit as y)
  double prominence = 0.0;  ///< height above the higher of the two surrounding bases (always >= 0)
};

struct PeakOptions {
  bool maxima = true;           ///< false: find minima (values and prominences of -y, values returned as y)
  double min_prominence = 0.0;  ///< keep peaks at least this prominent (unit of y)
  double min_separation = 0.0;  ///< s; of two peaks closer than this, keep the larger
  bool refine = true;           ///< parabolic refinement of time and value
};

/// Local extrema in time order. Prominence as in topography: from the peak,
/// go each way until a higher sample or the end; the base on that side is the
/// lowest sample passed; prominence = peak - max(left base, right base).
/// A flat top counts once, at its middle sample. The first and last samples are never peaks.
std::vector<Peak> find_peaks(const std::vector<double>& t, const std::vector<double>& y,
                             const PeakOptions& options = {});

enum class Crossing { up, down, both };

/// Times where y crosses `level`, by linear interpolation between samples.
/// `up`: from below to above; `down`: from above to below. A crossing counts
/// only once the signal has passed from one side of the band
/// [level - hysteresis, level + hysteresis] to the other (so noise at the
/// level is not counted many times); its time is that of the last crossing of
/// `level` on the way. A sample that only touches the level is no crossing.
std::vector<double> level_crossings(const std::vector<double>& t, const std::vector<double>& y,
                                    double level = 0.0, Crossing direction = Crossing::both,
                                    double hysteresis = 0.0);

/// First period: time between the first two upward crossings of `level`.
std::optional<double> first_period_from_crossings(const std::vector<double>& t,
                                                  const std::vector<double>& y, double level = 0.0,
                                                  double hysteresis = 0.0);

/// First period: time between the first two peaks found with `options`.
std::optional<double> first_period_from_peaks(const std::vector<double>& t, const std::vector<double>& y,
                                              const PeakOptions& options = {});

/// Damping ratio by the logarithmic decrement of the successive maxima of
/// y - level (`options.maxima` is forced true; peaks at or below level are
/// dropped). With amplitudes x_0 .. x_m, delta is the slope of a least-squares
/// line through ln x_k against k (for m = 1 it is ln(x_0 / x_1)), and
/// zeta = delta / sqrt(4 pi^2 + delta^2). `max_cycles` > 0 limits m.
/// Needs two peaks. On a noisy signal set `options.min_prominence` (e.g. a few
/// percent of the first amplitude) so that ripple is not taken for cycles.
std::optional<double> damping_ratio_log_decrement(const std::vector<double>& t, const std::vector<double>& y,
                                                  double level = 0.0, const PeakOptions& options = {},
                                                  int max_cycles = 0);

/// Mean frequency (Hz) from the upward crossings of `level` (see
/// level_crossings): (K - 1) / (c_K - c_1) for K crossings. Needs two crossings.
std::optional<double> dominant_frequency_crossings(const std::vector<double>& t, const std::vector<double>& y,
                                                   double level = 0.0, double hysteresis = 0.0);

/// The index from which the table no longer moves the record: the first
/// sample after the last one where `table_acceleration(t)` is not zero (0 if
/// it is zero throughout, t.size() if it moves to the end). A natural
/// frequency or a damping ratio is measured on the free motion from there.
template <class Accel>
std::size_t free_motion_start(const std::vector<double>& t, const Accel& table_acceleration) {
  for (std::size_t i = t.size(); i > 0; --i)
    if (table_acceleration(t[i - 1]) != 0.0) return i;
  return 0;
}

/// Frequency (Hz) of the largest spectral peak in [f_min, f_max]: the signal
/// is resampled uniformly (linear interpolation, as many samples as given),
/// its mean removed, Hann-windowed, zero-padded to at least 4x and
/// transformed by a radix-2 FFT; the peak bin is refined by a parabola through
/// the log-magnitudes of it and its neighbours. Needs 8 samples and a peak
/// inside the band.
std::optional<double> dominant_frequency_dft(const std::vector<double>& t, const std::vector<double>& y,
                                             double f_min = 0.0,
                                             double f_max = std::numeric_limits<double>::infinity());

/// A damped sine fitted to a free-decay record (fit_damped_sine).
struct DampedSine {
  double frequency = 0.0;          ///< the damped frequency omega / 2 pi (Hz), what the record oscillates at
  double damping_ratio = 0.0;      ///< sigma / sqrt(omega^2 + sigma^2) (1); negative for a growing record
  double amplitude = 0.0;          ///< sqrt(a^2 + b^2), the oscillation's amplitude at t0 (units of y)
  double relative_residual = 0.0;  ///< RMS of the residual over the RMS of y about its mean (1)
};

/// Least squares of y(t) = c0 + c1 (t - t0) + exp(-sigma (t - t0)) (a cos
/// omega (t - t0) + b sin omega (t - t0)) over all samples, t0 the first: a
/// mode decaying about a mean level that may drift. For each (omega, sigma)
/// the four linear coefficients are solved for (variable projection);
/// (omega, sigma) are found by Levenberg-Marquardt from omega = 2 pi
/// f_guess, sigma = 0. Unlike crossings about the record's mean it is not
/// biased by the decay over an incomplete last cycle or by the drift. The
/// undamped frequency is frequency / sqrt(1 - damping_ratio^2). nullopt if
/// there are fewer than 8 samples, the iteration does not converge, or the
/// fit leaves half of the signal's RMS or more.
std::optional<DampedSine> fit_damped_sine(const std::vector<double>& t, const std::vector<double>& y,
                                          double f_guess);

/// Time average of the piecewise-linear signal over [t0, t1] (exact
/// trapezoids, end points interpolated). The window must lie inside the data
/// and t1 > t0.
double mean_over_window(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1);

/// Linear interpolation of the samples at x (clamped to the end values outside).
double interpolate(const std::vector<double>& t, const std::vector<double>& y, double x);

}  // namespace seiche::analysis
