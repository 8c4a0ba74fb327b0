// Signal measurements: see analysis.h.
#include "seiche/core/analysis.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "seiche/core/errors.h"

namespace seiche::analysis {

namespace {

constexpr double pi = 3.14159265358979323846;

void check_samples(const std::vector<double>& t, const std::vector<double>& y, const char* who) {
  if (t.size() != y.size())
    throw RunError(std::string("analysis::") + who + ": " + std::to_string(t.size()) + " times but " +
                   std::to_string(y.size()) + " values");
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    if (!(t[i + 1] > t[i]))
      throw RunError(std::string("analysis::") + who + ": times not strictly increasing at sample " +
                     std::to_string(i + 1));
}

// Vertex of the parabola through three points (x_k, y_k); falls back to the
// middle point when they are collinear or the vertex leaves the bracket.
void parabola_vertex(double x0, double y0, double x1, double y1, double x2, double y2, double& xv, double& yv) {
  const double d0 = (y1 - y0) / (x1 - x0), d1 = (y2 - y1) / (x2 - x1);
  const double curvature = (d1 - d0) / (x2 - x0);  // half the second derivative
  xv = x1;
  yv = y1;
  if (curvature == 0.0) return;
  // y = y1 + b (x - x1) + c (x - x1)^2 with b the slope at x1.
  const double b = d0 + curvature * (x1 - x0);
  const double x = x1 - b / (2.0 * curvature);
  if (x < x0 || x > x2) return;
  xv = x;
  yv = y1 - b * b / (4.0 * curvature);
}

void fft_in_place(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::complex<double> w_len = std::polar(1.0, -2.0 * pi / static_cast<double>(len));
    for (std::size_t i = 0; i < n; i += len) {
      std::complex<double> w(1.0, 0.0);
      for (std::size_t k = 0; k < len / 2; ++k) {
        const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
        w *= w_len;
      }
    }
  }
}

}  // namespace

double interpolate(const std::vector<double>& t, const std::vector<double>& y, double x) {
  if (t.empty()) throw RunError("analysis::interpolate: no samples");
  if (x <= t.front()) return y.front();
  if (x >= t.back()) return y.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
  const double s = (x - t[i]) / (t[i + 1] - t[i]);
  return (1.0 - s) * y[i] + s * y[i + 1];
}

namespace {

// For every sample i, the lowest value between it and the nearest strictly
// higher sample on one side (or the end), i included: the "base" that the
// topographic prominence needs. One monotonic-stack pass, O(n): each stack
// entry carries the minimum of the samples it absorbed, so no walk is
// repeated (a naive walk is O(n^2) on a slowly decaying, noisy signal).
std::vector<double> base_towards(const std::vector<double>& y, bool leftwards) {
  const std::size_t n = y.size();
  std::vector<double> base(n);
  std::vector<std::pair<std::size_t, double>> stack;  // (index, min over its segment)
  for (std::size_t step = 0; step < n; ++step) {
    const std::size_t i = leftwards ? step : n - 1 - step;
    double low = y[i];
    while (!stack.empty() && y[stack.back().first] <= y[i]) {
      low = std::min(low, stack.back().second);
      stack.pop_back();
    }
    base[i] = low;
    stack.emplace_back(i, low);
  }
  return base;
}

}  // namespace

std::vector<Peak> find_peaks(const std::vector<double>& t, const std::vector<double>& y_in,
                             const PeakOptions& options) {
  check_samples(t, y_in, "find_peaks");
  const double sign = options.maxima ? 1.0 : -1.0;
  std::vector<double> y(y_in.size());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = sign * y_in[i];
  const std::size_t n = y.size();
  const std::vector<double> left_base = base_towards(y, true);
  const std::vector<double> right_base = base_towards(y, false);

  std::vector<Peak> peaks;
  std::size_t i = 1;
  while (i + 1 < n) {
    if (!(y[i] > y[i - 1])) {
      ++i;
      continue;
    }
    std::size_t j = i;  // end of a possible plateau
    while (j + 1 < n && y[j + 1] == y[i]) ++j;
    if (j + 1 < n && y[j + 1] < y[i]) {
      Peak p;
      p.index = (i + j) / 2;
      p.prominence = y[i] - std::max(left_base[i], right_base[j]);
      p.time = t[p.index];
      p.value = y[p.index];
      if (options.refine && i == j)
        parabola_vertex(t[i - 1], y[i - 1], t[i], y[i], t[i + 1], y[i + 1], p.time, p.value);
      if (p.prominence >= options.min_prominence) peaks.push_back(p);
    }
    i = j + 1;
  }

  if (options.min_separation > 0.0 && peaks.size() > 1) {
    // Keep the largest first; drop its neighbours (in time order) closer
    // than the separation.
    std::vector<std::size_t> order(peaks.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return peaks[a].value > peaks[b].value; });
    std::vector<bool> keep(peaks.size(), true);
    for (std::size_t a : order) {
      if (!keep[a]) continue;
      for (std::size_t b = a; b-- > 0 && peaks[a].time - peaks[b].time < options.min_separation;) keep[b] = false;
      for (std::size_t b = a + 1; b < peaks.size() && peaks[b].time - peaks[a].time < options.min_separation; ++b)
        keep[b] = false;
    }
    std::vector<Peak> kept;
    for (std::size_t k = 0; k < peaks.size(); ++k)
      if (keep[k]) kept.push_back(peaks[k]);
    peaks.swap(kept);
  }
  for (Peak& p : peaks) p.value *= sign;
  return peaks;
}

std::vector<double> level_crossings(const std::vector<double>& t, const std::vector<double>& y, double level,
                                    Crossing direction, double hysteresis) {
  check_samples(t, y, "level_crossings");
  if (!(hysteresis >= 0.0)) throw RunError("analysis::level_crossings: hysteresis must be >= 0");
  // A crossing counts once the signal has gone from one side of the band
  // [level - h, level + h] to the other; its time is that of the last
  // crossing of `level` itself on the way (linear interpolation). With h = 0
  // a sample that only touches the level is no crossing.
  enum class Side { unknown, below, above } side = Side::unknown;
  double last_up = 0.0, last_down = 0.0;
  std::vector<double> out;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double b = y[i] - level;
    if (i > 0) {
      const double a = y[i - 1] - level;
      if ((a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0)) {
        const double tc = t[i - 1] + (t[i] - t[i - 1]) * a / (a - b);
        (a < 0.0 ? last_up : last_down) = tc;
      }
    }
    if (b < -hysteresis) {
      if (side == Side::above && direction != Crossing::up) out.push_back(last_down);
      side = Side::below;
    } else if (b > hysteresis) {
      if (side == Side::below && direction != Crossing::down) out.push_back(last_up);
      side = Side::above;
    }
  }
  return out;
}

std::optional<double> first_period_from_crossings(const std::vector<double>& t, const std::vector<double>& y,
                                                  double level, double hysteresis) {
  const std::vector<double> c = level_crossings(t, y, level, Crossing::up, hysteresis);
  if (c.size() < 2) return std::nullopt;
  return c[1] - c[0];
}

std::optional<double> first_period_from_peaks(const std::vector<double>& t, const std::vector<double>& y,
                                              const PeakOptions& options) {
  const std::vector<Peak> p = find_peaks(t, y, options);
  if (p.size() < 2) return std::nullopt;
  return p[1].time - p[0].time;
}

std::optional<double> damping_ratio_log_decrement(const std::vector<double>& t, const std::vector<double>& y,
                                                  double level, const PeakOptions& options, int max_cycles) {
  PeakOptions opt = options;
  opt.maxima = true;
  std::vector<double> amplitude;
  for (const Peak& p : find_peaks(t, y, opt))
    if (p.value > level) amplitude.push_back(p.value - level);
  if (max_cycles > 0 && static_cast<int>(amplitude.size()) > max_cycles + 1) amplitude.resize(max_cycles + 1);
  if (amplitude.size() < 2) return std::nullopt;
  // Least-squares slope of ln(x_k) against k.
  const double m = static_cast<double>(amplitude.size());
  double sk = 0.0, sl = 0.0, skk = 0.0, skl = 0.0;
  for (std::size_t k = 0; k < amplitude.size(); ++k) {
    const double kk = static_cast<double>(k), l = std::log(amplitude[k]);
    sk += kk;
    sl += l;
    skk += kk * kk;
    skl += kk * l;
  }
  const double delta = -(m * skl - sk * sl) / (m * skk - sk * sk);
  return delta / std::sqrt(4.0 * pi * pi + delta * delta);
}

std::optional<double> dominant_frequency_crossings(const std::vector<double>& t, const std::vector<double>& y,
                                                   double level, double hysteresis) {
  const std::vector<double> c = level_crossings(t, y, level, Crossing::up, hysteresis);
  if (c.size() < 2) return std::nullopt;
  return static_cast<double>(c.size() - 1) / (c.back() - c.front());
}

std::optional<double> dominant_frequency_dft(const std::vector<double>& t, const std::vector<double>& y,
                                             double f_min, double f_max) {
  check_samples(t, y, "dominant_frequency_dft");
  const std::size_t n = t.size();
  if (n < 8) return std::nullopt;
  const double dt = (t.back() - t.front()) / static_cast<double>(n - 1);
  std::vector<double> u(n);
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = interpolate(t, y, t.front() + dt * static_cast<double>(i));
    mean += u[i];
  }
  mean /= static_cast<double>(n);
  std::size_t n_fft = 1;
  while (n_fft < 4 * n) n_fft <<= 1;
  std::vector<std::complex<double>> a(n_fft, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double hann = 0.5 - 0.5 * std::cos(2.0 * pi * static_cast<double>(i) / static_cast<double>(n - 1));
    a[i] = (u[i] - mean) * hann;
  }
  fft_in_place(a);
  const double df = 1.0 / (dt * static_cast<double>(n_fft));
  std::size_t best = 0;
  double best_mag = 0.0;
  for (std::size_t k = 1; k < n_fft / 2; ++k) {
    const double f = df * static_cast<double>(k);
    if (f < f_min || f > f_max) continue;
    const double mag = std::abs(a[k]);
    // Only a local maximum of the spectrum is a peak (not a band edge on a slope).
    if (mag > best_mag && mag >= std::abs(a[k - 1]) && mag >= std::abs(a[k + 1])) {
      best = k;
      best_mag = mag;
    }
  }
  if (best == 0 || best_mag <= 0.0) return std::nullopt;
  const double lm = std::log(std::max(std::abs(a[best - 1]), 1e-300));
  const double l0 = std::log(best_mag);
  const double lp = std::log(std::max(std::abs(a[best + 1]), 1e-300));
  const double denom = lm - 2.0 * l0 + lp;
  const double shift = denom != 0.0 ? 0.5 * (lm - lp) / denom : 0.0;
  return df * (static_cast<double>(best) + std::clamp(shift, -0.5, 0.5));
}

namespace {

// The damped-sine model's residual at (omega, sigma), its four linear
// coefficients solved for by least squares (column-pivoted QR).
struct DampedSineResidual {
  const std::vector<double>& t;
  const std::vector<double>& y;
  Eigen::VectorXd r;
  Eigen::Vector4d coeff = Eigen::Vector4d::Zero();

  double operator()(double omega, double sigma) {
    const Eigen::Index n = static_cast<Eigen::Index>(t.size());
    const double t0 = t.front(), span = t.back() - t.front();
    Eigen::MatrixXd a(n, 4);
    Eigen::VectorXd b(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double tau = t[static_cast<std::size_t>(i)] - t0, e = std::exp(-sigma * tau);
      a(i, 0) = 1.0;
      a(i, 1) = tau / span - 0.5;
      a(i, 2) = e * std::cos(omega * tau);
      a(i, 3) = e * std::sin(omega * tau);
      b(i) = y[static_cast<std::size_t>(i)];
    }
    coeff = a.colPivHouseholderQr().solve(b);
    r = b - a * coeff;
    const double ss = r.squaredNorm();
    return std::isfinite(ss) ? ss : std::numeric_limits<double>::infinity();
  }
};

}  // namespace

std::optional<DampedSine> fit_damped_sine(const std::vector<double>& t, const std::vector<double>& y,
                                          double f_guess) {
  check_samples(t, y, "fit_damped_sine");
  const std::size_t n = t.size();
  if (n < 8 || !(f_guess > 0.0) || !(t.back() > t.front())) return std::nullopt;
  DampedSineResidual model{t, y, {}};
  Eigen::Vector2d p(2.0 * pi * f_guess, 0.0);  // (omega, sigma)
  double ss = model(p(0), p(1));
  double lambda = 1e-3;
  int accepted = 0;
  bool converged = false;
  for (int it = 0; it < 200 && std::isfinite(ss) && !converged; ++it) {
    const Eigen::VectorXd r0 = model.r;
    // Forward differences of the residual in omega and sigma, on omega's scale.
    const double h = 1e-7 * std::max(1.0, std::abs(p(0)));
    Eigen::MatrixXd jac(static_cast<Eigen::Index>(n), 2);
    model(p(0) + h, p(1));
    jac.col(0) = (model.r - r0) / h;
    model(p(0), p(1) + h);
    jac.col(1) = (model.r - r0) / h;
    const Eigen::Matrix2d jtj = jac.transpose() * jac;
    const Eigen::Vector2d g = jac.transpose() * r0;
    // At the minimum the residual is orthogonal to the Jacobian's columns
    // (More's test: the cosine of the angle between them).
    const double rn = r0.norm();
    double cosine = 0.0;
    for (int k = 0; k < 2; ++k)
      if (jtj(k, k) > 0.0 && rn > 0.0) cosine = std::max(cosine, std::abs(g(k)) / (std::sqrt(jtj(k, k)) * rn));
    if (rn == 0.0 || cosine <= 1e-6) {
      converged = true;
      break;
    }
    bool stepped = false;
    for (int tries = 0; tries < 30 && !stepped; ++tries) {
      Eigen::Matrix2d m = jtj;
      m.diagonal() *= 1.0 + lambda;
      const Eigen::Vector2d d = -m.ldlt().solve(g);
      const double trial = d.allFinite() ? model(p(0) + d(0), p(1) + d(1)) : std::numeric_limits<double>::infinity();
      if (trial <= ss) {
        p += d;
        const double drop = ss - trial;
        ss = trial;
        lambda = std::max(lambda * 0.3, 1e-12);
        stepped = true;
        ++accepted;
        // A step that no longer moves the parameters or the sum.
        converged = lambda < 1.0 && (d.norm() <= 1e-12 * std::abs(p(0)) || drop <= 1e-15 * ss);
      } else {
        lambda *= 10.0;
      }
    }
    // No descent left: at the minimum to round-off if the residual is nearly
    // orthogonal to the Jacobian (its finite differences limit the test).
    if (!stepped) {
      converged = accepted > 0 && cosine <= 1e-4;
      break;
    }
  }
  ss = model(p(0), p(1));  // the coefficients at the solution
  // omega and -omega are the same model (b changes sign).
  const double omega = std::abs(p(0)), sigma = p(1);
  double mean = 0.0, var = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(n);
  for (double v : y) var += (v - mean) * (v - mean);
  const double rel = var > 0.0 ? std::sqrt(ss / var) : 0.0;
  if (!converged || !std::isfinite(ss) || !(omega > 0.0) || !(rel < 0.5)) return std::nullopt;
  DampedSine out;
  out.frequency = omega / (2.0 * pi);
  out.damping_ratio = sigma / std::hypot(omega, sigma);
  out.amplitude = std::hypot(model.coeff(2), model.coeff(3));
  out.relative_residual = rel;
  return out;
}

double mean_over_window(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1) {
  check_samples(t, y, "mean_over_window");
  if (t.empty() || !(t1 > t0) || t0 < t.front() || t1 > t.back())
    throw RunError("analysis::mean_over_window: window [" + std::to_string(t0) + ", " + std::to_string(t1) +
                   "] s is empty or outside the data [" + (t.empty() ? std::string("none") :
                   std::to_string(t.front()) + ", " + std::to_string(t.back())) + "] s");
  double integral = 0.0;
  double x = t0, yx = interpolate(t, y, t0);
  std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), t0) - t.begin());
  while (x < t1) {
    const double next = i < t.size() ? std::min(t[i], t1) : t1;
    const double ynext = interpolate(t, y, next);
    integral += 0.5 * (yx + ynext) * (next - x);
    x = next;
    yx = ynext;
    ++i;
  }
  return integral / (t1 - t0);
}

}  // namespace seiche::analysis
