// Shake-table excitations (see excitations.h and docs/excitations.md) and
// `make_excitation`, which reads the scene's `excitation` section.
#include "seiche/core/excitations.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <regex>
#include <sstream>

#include "seiche/core/analysis.h"
#include "seiche/core/config.h"
#include "seiche/core/errors.h"
#include "seiche/core/format.h"
#include "seiche/core/limits.h"

namespace seiche {

namespace {

constexpr double pi = 3.14159265358979323846;

// Strict number parse: the whole token must be a finite number.
bool parse_token(const std::string& token, double& value) {
  if (token.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && errno != ERANGE && std::isfinite(value);
}

[[noreturn]] void file_error(const std::string& path, int line, const std::string& what) {
  throw InputError(path + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

// A record of n samples is held as about ten arrays of doubles while the
// excitation is built (time and value, their window and resampled copies,
// the baseline fit, the integrated velocity and displacement).
constexpr double kRecordBytesPerSample = 10 * sizeof(double);

// Refuses (through `fail`, which throws) a record whose samples would not fit
// in the memory limit (seiche/core/limits.h).
template <typename Fail>
void check_record_memory(double samples, const Fail& fail) {
  const double bytes = samples * kRecordBytesPerSample;
  if (!(bytes <= memory_limit_bytes())) fail(memory_estimate_exceeds(bytes));
}

std::ifstream open_or_fail(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    const bool exists = std::filesystem::exists(path);
    file_error(path, 0, exists ? "cannot be read" : "no such file");
  }
  return in;
}

}  // namespace

// --- sine ---------------------------------------------------------------------

SineExcitation::SineExcitation(const Params& p) : p_(p), omega_(2.0 * pi * p.frequency) {
  SEICHE_CHECK(p.frequency > 0.0 && std::isfinite(p.frequency), "sine frequency must be positive");
  SEICHE_CHECK(p.duration > 0.0, "sine duration must be positive");
}

double SineExcitation::v_in(double tau) const {
  const double th = omega_ * tau + p_.phase;
  if (p_.initial_state == Start::periodic) return -p_.amplitude / omega_ * std::cos(th);
  return p_.amplitude / omega_ * (std::cos(p_.phase) - std::cos(th));
}

double SineExcitation::d_in(double tau) const {
  const double th = omega_ * tau + p_.phase;
  const double w2 = omega_ * omega_;
  if (p_.initial_state == Start::periodic) return -p_.amplitude / w2 * std::sin(th);
  return p_.amplitude / omega_ * std::cos(p_.phase) * tau
         - p_.amplitude / w2 * (std::sin(th) - std::sin(p_.phase));
}

double SineExcitation::acceleration(double t) const {
  const double tau = t - p_.start;
  if (tau < 0.0 || tau > p_.duration) return 0.0;
  return p_.amplitude * std::sin(omega_ * tau + p_.phase);
}

double SineExcitation::velocity(double t) const {
  const double tau = std::min(t - p_.start, p_.duration);
  return v_in(std::max(tau, 0.0));
}

double SineExcitation::displacement(double t) const {
  const double tau = t - p_.start;
  // Outside the active interval the table coasts: d is linear in t.
  if (tau < 0.0) return d_in(0.0) + v_in(0.0) * tau;
  if (tau > p_.duration) return d_in(p_.duration) + v_in(p_.duration) * (tau - p_.duration);
  return d_in(tau);
}

std::string SineExcitation::describe() const {
  std::ostringstream os;
  os << "sine: a = " << fmt(p_.amplitude, 4) << " m/s^2 sin(2 pi " << fmt(p_.frequency, 4)
     << " Hz (t - " << fmt(p_.start, 4) << " s) + " << fmt(p_.phase, 4) << ")";
  if (std::isfinite(p_.duration)) os << " for " << fmt(p_.duration, 4) << " s";
  os << ", start "
     << (p_.initial_state == Start::rest ? "at rest" : "on the periodic motion") << " (v0 = "
     << fmt(v_in(0.0), 4) << " m/s, d0 = " << fmt(d_in(0.0), 4) << " m)";
  return os.str();
}

// --- Makris-Black pulses --------------------------------------------------------

double makris_black_phase(int n) {
  SEICHE_CHECK(n >= 1, "Makris-Black Cn pulse needs n >= 1, got " + std::to_string(n));
  // f is strictly decreasing on [0, pi/2] (f' = -((2n+1) pi - 2 phi) cos(phi)),
  // f(0) = 2 > 0 > f(pi/2) = -2 n pi: one root, bracketed Newton converges.
  const double c = (2.0 * n + 1.0) * pi;
  auto f = [c](double x) { return 2.0 * std::cos(x) - (c - 2.0 * x) * std::sin(x); };
  auto df = [c](double x) { return -(c - 2.0 * x) * std::cos(x); };
  double lo = 0.0, hi = 0.5 * pi, x = 0.1;
  for (int it = 0; it < 200; ++it) {
    const double fx = f(x);
    if (fx > 0.0) lo = x; else hi = x;
    double next = x - fx / df(x);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) < 1e-15) return next;
    x = next;
  }
  return x;
}

MakrisBlackPulse::MakrisBlackPulse(const Params& p) : p_(p), omega_(2.0 * pi / p.period) {
  SEICHE_CHECK(p.period > 0.0 && std::isfinite(p.period), "pulse period must be positive");
  switch (p.type) {
    case Type::A:
      phi0_ = -0.5 * pi;  // a_p cos(w t - pi/2) = a_p sin(w t)
      duration_ = p.period;
      break;
    case Type::B:
      phi0_ = 0.0;
      duration_ = p.period;
      break;
    case Type::C:
      phi0_ = makris_black_phase(p.n);
      duration_ = (p.n + 0.5 - phi0_ / pi) * p.period;
      break;
  }
}

double MakrisBlackPulse::v_in(double tau) const {
  return p_.amplitude / omega_ * (std::sin(omega_ * tau + phi0_) - std::sin(phi0_));
}

double MakrisBlackPulse::d_in(double tau) const {
  return p_.amplitude / (omega_ * omega_) * (std::cos(phi0_) - std::cos(omega_ * tau + phi0_))
         - p_.amplitude / omega_ * std::sin(phi0_) * tau;
}

double MakrisBlackPulse::acceleration(double t) const {
  const double tau = t - p_.start;
  if (tau < 0.0 || tau > duration_) return 0.0;
  return p_.amplitude * std::cos(omega_ * tau + phi0_);
}

double MakrisBlackPulse::velocity(double t) const {
  const double tau = t - p_.start;
  if (tau <= 0.0) return 0.0;
  return v_in(std::min(tau, duration_));
}

double MakrisBlackPulse::displacement(double t) const {
  const double tau = t - p_.start;
  if (tau <= 0.0) return 0.0;
  if (tau > duration_) return d_in(duration_) + v_in(duration_) * (tau - duration_);
  return d_in(tau);
}

std::string MakrisBlackPulse::describe() const {
  std::ostringstream os;
  const char* name = p_.type == Type::A ? "A" : p_.type == Type::B ? "B" : "C";
  os << "Makris-Black pulse " << name;
  if (p_.type == Type::C) os << p_.n << " (phi = " << fmt(phi0_ / pi, 5) << " pi)";
  os << ": a_p = " << fmt(p_.amplitude, 4) << " m/s^2, T_p = " << fmt(p_.period, 4) << " s, from t = "
     << fmt(p_.start, 4) << " s to " << fmt(end_time(), 4) << " s; final v = "
     << fmt(velocity(end_time()), 4) << " m/s, final d = " << fmt(displacement(end_time()), 4) << " m";
  return os.str();
}

// --- sampled acceleration --------------------------------------------------------

SampledExcitation::SampledExcitation(std::vector<double> time, std::vector<double> acceleration,
                                     double v0, double d0, std::string description)
    : t_(std::move(time)), a_(std::move(acceleration)), description_(std::move(description)) {
  SEICHE_CHECK(t_.size() >= 2 && t_.size() == a_.size(),
               "sampled excitation needs >= 2 samples and as many times as values");
  v_.resize(t_.size());
  d_.resize(t_.size());
  v_[0] = v0;
  d_[0] = d0;
  for (std::size_t i = 0; i + 1 < t_.size(); ++i) {
    const double h = t_[i + 1] - t_[i];
    SEICHE_CHECK(h > 0.0, "sample times must be strictly increasing");
    v_[i + 1] = v_[i] + 0.5 * h * (a_[i] + a_[i + 1]);
    d_[i + 1] = d_[i] + v_[i] * h + h * h * (2.0 * a_[i] + a_[i + 1]) / 6.0;
  }
}

std::size_t SampledExcitation::segment(double t) const {
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - t_.begin());
  return std::min(i == 0 ? 0 : i - 1, t_.size() - 2);
}

double SampledExcitation::acceleration(double t) const {
  if (t < t_.front() || t > t_.back()) return 0.0;
  const std::size_t i = segment(t);
  const double s = (t - t_[i]) / (t_[i + 1] - t_[i]);
  return (1.0 - s) * a_[i] + s * a_[i + 1];
}

double SampledExcitation::velocity(double t) const {
  if (t <= t_.front()) return v_.front();
  if (t >= t_.back()) return v_.back();
  const std::size_t i = segment(t);
  const double h = t_[i + 1] - t_[i], s = t - t_[i];
  return v_[i] + a_[i] * s + (a_[i + 1] - a_[i]) * s * s / (2.0 * h);
}

double SampledExcitation::displacement(double t) const {
  if (t <= t_.front()) return d_.front() + v_.front() * (t - t_.front());
  if (t >= t_.back()) return d_.back() + v_.back() * (t - t_.back());
  const std::size_t i = segment(t);
  const double h = t_[i + 1] - t_[i], s = t - t_[i];
  return d_[i] + v_[i] * s + 0.5 * a_[i] * s * s + (a_[i + 1] - a_[i]) * s * s * s / (6.0 * h);
}

double SampledExcitation::peak_acceleration() const {
  double peak = 0.0;
  for (double a : a_) peak = std::max(peak, std::abs(a));
  return peak;
}

double SampledExcitation::peak_acceleration_time() const {
  std::size_t best = 0;
  for (std::size_t i = 0; i < a_.size(); ++i)
    if (std::abs(a_[i]) > std::abs(a_[best])) best = i;
  return t_[best];
}

// --- record readers ---------------------------------------------------------------

SampledSignal read_peer_at2(const std::string& path) {
  std::ifstream in = open_or_fail(path);
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  while (header.size() < 4 && std::getline(in, line)) {
    ++line_no;
    header.push_back(line);
  }
  if (header.size() < 4)
    file_error(path, line_no, "a PEER AT2 file has four header lines; the file ends after " +
                                  std::to_string(header.size()));
  static const std::regex units_re(R"((^|[^A-Za-z])[gG]([^A-Za-z]|$))");
  if (!std::regex_search(header[2], units_re))
    file_error(path, 3, "the units line must say the values are in g, got '" + header[2] + "'");
  // The NGA-West2 header line, and the older "  3000    .0100    NPTS, DT".
  static const std::regex npts_re(
      R"(^\s*NPTS\s*=\s*([0-9]+)\s*,?\s*DT\s*=\s*([-+0-9.eE]+)\s*(SEC)?[\s,]*$)",
      std::regex::icase);
  static const std::regex npts_old_re(R"(^\s*([0-9]+)\s+([-+0-9.eE]+)\s+NPTS\s*,?\s*DT\b.*$)",
                                      std::regex::icase);
  std::smatch m;
  if (!std::regex_search(header[3], m, npts_re) && !std::regex_search(header[3], m, npts_old_re))
    file_error(path, 4, "expected 'NPTS= <count>, DT= <step> SEC', got '" + header[3] + "'");
  errno = 0;
  const long npts = std::strtol(m[1].str().c_str(), nullptr, 10);
  const bool npts_overflows = errno == ERANGE;
  double dt = 0.0;
  if (!parse_token(m[2].str(), dt) || !(dt > 0.0))
    file_error(path, 4, "DT must be a positive number, got '" + m[2].str() + "'");
  if (npts < 2) file_error(path, 4, "NPTS must be at least 2, got " + std::to_string(npts));
  // The count is checked against the file before anything is allocated for
  // it: each value takes at least two characters (a digit and a separator).
  std::error_code size_error;
  const auto file_bytes = std::filesystem::file_size(path, size_error);
  if (npts_overflows || (!size_error && static_cast<double>(npts) > 0.5 * static_cast<double>(file_bytes)))
    file_error(path, 4, "NPTS = " + m[1].str() + ": a file of " +
                            (size_error ? std::string("this size") : std::to_string(file_bytes) + " bytes") +
                            " cannot hold that many values");
  check_record_memory(static_cast<double>(npts), [&](const std::string& what) {
    file_error(path, 4, "NPTS = " + std::to_string(npts) + ": " + what);
  });

  SampledSignal out;
  out.value.reserve(static_cast<std::size_t>(npts));
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream tokens(line);
    std::string token;
    while (tokens >> token) {
      double v = 0.0;
      if (!parse_token(token, v)) file_error(path, line_no, "'" + token + "' is not a number");
      if (static_cast<long>(out.value.size()) >= npts)
        file_error(path, line_no, "more values than NPTS = " + std::to_string(npts));
      out.value.push_back(v * standard_gravity);
    }
  }
  if (static_cast<long>(out.value.size()) != npts)
    file_error(path, line_no, "found " + std::to_string(out.value.size()) +
                                  " values but the header says NPTS = " + std::to_string(npts));
  out.time.resize(out.value.size());
  for (std::size_t i = 0; i < out.time.size(); ++i) out.time[i] = static_cast<double>(i) * dt;
  return out;
}

SampledSignal read_two_column_table(const std::string& path) {
  std::ifstream in = open_or_fail(path);
  SampledSignal out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream tokens(line);
    std::vector<std::string> cols;
    std::string token;
    while (tokens >> token) cols.push_back(token);
    if (cols.empty()) continue;
    if (cols.size() != 2)
      file_error(path, line_no, "expected two columns (time, value), found " + std::to_string(cols.size()));
    double t = 0.0, v = 0.0;
    if (!parse_token(cols[0], t)) file_error(path, line_no, "'" + cols[0] + "' is not a number");
    if (!parse_token(cols[1], v)) file_error(path, line_no, "'" + cols[1] + "' is not a number");
    if (!out.time.empty() && !(t > out.time.back()))
      file_error(path, line_no, "time " + fmt(t, 8) + " s does not increase (previous " +
                                    fmt(out.time.back(), 8) + " s)");
    out.time.push_back(t);
    out.value.push_back(v);
  }
  if (out.time.size() < 2)
    file_error(path, line_no, "a table needs at least 2 rows, found " + std::to_string(out.time.size()));
  return out;
}

// --- baseline correction and splines --------------------------------------------

namespace {

// Exact velocity and displacement at the samples of a piecewise-linear
// acceleration starting from rest.
void integrate_samples(const std::vector<double>& t, const std::vector<double>& a,
                       std::vector<double>& v, std::vector<double>& d) {
  const std::size_t n = t.size();
  v.assign(n, 0.0);
  d.assign(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = t[i + 1] - t[i];
    v[i + 1] = v[i] + 0.5 * h * (a[i] + a[i + 1]);
    d[i + 1] = d[i] + v[i] * h + h * h * (2.0 * a[i] + a[i + 1]) / 6.0;
  }
}

}  // namespace

std::vector<double> baseline_correct(const std::vector<double>& time,
                                     const std::vector<double>& acceleration, int order,
                                     bool end_at_rest) {
  SEICHE_CHECK(order >= 2 && order <= 10, "baseline order must be in [2, 10]");
  SEICHE_CHECK(!end_at_rest || order >= 3, "an end-at-rest baseline needs order >= 3");
  const std::size_t n = time.size();
  SEICHE_CHECK(n >= 2 && acceleration.size() == n, "baseline needs matching samples");
  const int m = order - 1;  // acceleration basis s^0 .. s^(order-2)
  const double t0 = time.front(), span = time.back() - time.front();

  // The correction's displacement is linear in its coefficients, so the fit
  // is done on the exact double integrals of the sampled basis functions: the
  // corrected record is then still a piecewise-linear acceleration.
  std::vector<double> v, d;
  integrate_samples(time, acceleration, v, d);
  Eigen::MatrixXd basis_d(n, m);
  Eigen::RowVectorXd end_v(m), end_d(m);
  std::vector<std::vector<double>> basis_a(m, std::vector<double>(n));
  for (int j = 0; j < m; ++j) {
    for (std::size_t i = 0; i < n; ++i) basis_a[j][i] = std::pow((time[i] - t0) / span, j);
    std::vector<double> bv, bd;
    integrate_samples(time, basis_a[j], bv, bd);
    for (std::size_t i = 0; i < n; ++i) basis_d(i, j) = bd[i];
    end_v(j) = bv.back();
    end_d(j) = bd.back();
  }
  // Trapezoidal time weights: the fit minimises the integral of d^2 over time.
  Eigen::VectorXd w(n), dv(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double left = i > 0 ? time[i] - time[i - 1] : 0.0;
    const double right = i + 1 < n ? time[i + 1] - time[i] : 0.0;
    w(i) = 0.5 * (left + right);
    dv(i) = d[i];
  }
  const Eigen::MatrixXd g = basis_d.transpose() * w.asDiagonal() * basis_d;
  const Eigen::VectorXd rhs = basis_d.transpose() * w.asDiagonal() * dv;
  Eigen::VectorXd c;
  if (end_at_rest) {
    // KKT system of the equality-constrained least squares.
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(m + 2, m + 2);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(m + 2);
    k.topLeftCorner(m, m) = g;
    k.block(m, 0, 1, m) = end_v;
    k.block(m + 1, 0, 1, m) = end_d;
    k.block(0, m, m, 1) = end_v.transpose();
    k.block(0, m + 1, m, 1) = end_d.transpose();
    r.head(m) = rhs;
    r(m) = v.back();
    r(m + 1) = d.back();
    c = k.fullPivLu().solve(r).head(m);
  } else {
    c = g.ldlt().solve(rhs);
  }
  SEICHE_CHECK(c.allFinite(), "baseline fit is singular (too few samples for its order)");
  std::vector<double> out = acceleration;
  for (int j = 0; j < m; ++j)
    for (std::size_t i = 0; i < n; ++i) out[i] -= c(j) * basis_a[j][i];
  return out;
}

std::vector<double> spline_acceleration(const std::vector<double>& time,
                                        const std::vector<double>& displacement, double& v0) {
  const std::size_t n = time.size();
  SEICHE_CHECK(n >= 2 && displacement.size() == n, "spline needs matching samples");
  std::vector<double> moment(n, 0.0);
  if (n > 2) {
    // Natural spline: tridiagonal system for the interior moments (Thomas algorithm).
    const std::size_t k = n - 2;
    std::vector<double> diag(k), upper(k), rhs(k);
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t i = j + 1;
      const double h0 = time[i] - time[i - 1], h1 = time[i + 1] - time[i];
      diag[j] = 2.0 * (h0 + h1);
      upper[j] = h1;
      rhs[j] = 6.0 * ((displacement[i + 1] - displacement[i]) / h1 -
                      (displacement[i] - displacement[i - 1]) / h0);
    }
    for (std::size_t j = 1; j < k; ++j) {
      const double lower = time[j + 1] - time[j];  // h_{i-1} for row j (i = j + 1)
      const double f = lower / diag[j - 1];
      diag[j] -= f * upper[j - 1];
      rhs[j] -= f * rhs[j - 1];
    }
    for (std::size_t j = k; j-- > 0;) {
      const double next = j + 1 < k ? moment[j + 2] : 0.0;
      moment[j + 1] = (rhs[j] - upper[j] * next) / diag[j];
    }
  }
  const double h0 = time[1] - time[0];
  v0 = (displacement[1] - displacement[0]) / h0 - h0 * (2.0 * moment[0] + moment[1]) / 6.0;
  return moment;
}

// --- make_excitation ------------------------------------------------------------------

namespace {

using analysis::interpolate;

// Samples of [start, end]: interpolated end points plus the samples inside.
SampledSignal cut_window(const SampledSignal& in, double start, double end) {
  SampledSignal out;
  const double tol = 1e-9 * (in.time.back() - in.time.front());
  out.time.push_back(start);
  out.value.push_back(interpolate(in.time, in.value, start));
  for (std::size_t i = 0; i < in.time.size(); ++i) {
    if (in.time[i] > start + tol && in.time[i] < end - tol) {
      out.time.push_back(in.time[i]);
      out.value.push_back(in.value[i]);
    }
  }
  out.time.push_back(end);
  out.value.push_back(interpolate(in.time, in.value, end));
  return out;
}

// Mean of the piecewise-linear signal over [lo, hi] clipped to the data.
double box_average(const std::vector<double>& t, const std::vector<double>& y, double lo, double hi) {
  lo = std::max(lo, t.front());
  hi = std::min(hi, t.back());
  if (!(hi > lo)) return interpolate(t, y, lo);
  return analysis::mean_over_window(t, y, lo, hi);
}

// Uniform resampling of [t0, t1] at step dt (the last step may be shorter).
// Refining interpolates; coarsening averages over each new step first so the
// record does not alias (a box filter of width dt).
SampledSignal resample(const SampledSignal& in, double dt) {
  const double t0 = in.time.front(), t1 = in.time.back();
  double finest = t1 - t0;
  for (std::size_t i = 0; i + 1 < in.time.size(); ++i) finest = std::min(finest, in.time[i + 1] - in.time[i]);
  const bool coarsen = dt > finest * (1.0 + 1e-9);
  SampledSignal out;
  const long n_steps = std::max(1L, static_cast<long>(std::ceil((t1 - t0) / dt - 1e-9)));
  for (long k = 0; k <= n_steps; ++k) {
    const double t = std::min(t0 + static_cast<double>(k) * dt, t1);
    // A last step shorter than 1 % of dt (round-off) merges into the one before.
    if (k == n_steps && k > 1 && t - out.time.back() < 0.01 * dt) {
      out.time.pop_back();
      out.value.pop_back();
    }
    out.time.push_back(t);
    out.value.push_back(coarsen ? box_average(in.time, in.value, t - 0.5 * dt, t + 0.5 * dt)
                                : interpolate(in.time, in.value, t));
  }
  return out;
}

// Centered moving average over a time window of `width` seconds.
std::vector<double> moving_average(const std::vector<double>& t, const std::vector<double>& y, double width) {
  std::vector<double> out(y.size());
  std::size_t lo = 0, hi = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    while (hi < y.size() && t[hi] <= t[i] + 0.5 * width) sum += y[hi++];
    while (t[lo] < t[i] - 0.5 * width) sum -= y[lo++];
    out[i] = sum / static_cast<double>(hi - lo);
  }
  return out;
}

std::string resolve_path(const std::string& file, const std::string& scene_dir) {
  const std::filesystem::path p(file);
  if (p.is_absolute() || scene_dir.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(scene_dir) / p).lexically_normal().string();
}

// Any finite number (Range::any() admits +-inf).
Range finite_number() {
  return Range::open(-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
}

std::shared_ptr<const Excitation> make_sine(const ConfigNode& s) {
  SineExcitation::Params p;
  p.amplitude = s.number("amplitude", finite_number());
  const bool has_f = s.has("frequency"), has_T = s.has("period");
  if (has_f == has_T) s.fail(has_f ? "period" : "frequency", "give exactly one of 'frequency' (Hz) and 'period' (s)");
  p.frequency = has_f ? s.number("frequency", Range::positive()) : 1.0 / s.number("period", Range::positive());
  p.start = s.number("start", 0.0, Range::non_negative());
  p.phase = s.number("phase", 0.0, Range::closed(-2.0 * pi, 2.0 * pi));
  const bool has_d = s.has("duration"), has_n = s.has("cycles");
  if (has_d && has_n) s.fail("cycles", "give at most one of 'duration' (s) and 'cycles'");
  if (has_d) p.duration = s.number("duration", Range::positive());
  if (has_n) p.duration = s.number("cycles", Range::positive()) / p.frequency;
  p.initial_state = s.choice("initial_state", {"rest", "periodic"}, "rest") == "rest"
                        ? SineExcitation::Start::rest
                        : SineExcitation::Start::periodic;
  return std::make_shared<SineExcitation>(p);
}

std::shared_ptr<const Excitation> make_pulse(const ConfigNode& s, MakrisBlackPulse::Type type) {
  MakrisBlackPulse::Params p;
  p.type = type;
  p.period = s.number("period", Range::positive());
  p.amplitude = s.number("amplitude", finite_number());
  p.start = s.number("start", 0.0, Range::non_negative());
  if (type == MakrisBlackPulse::Type::C) p.n = s.integer("n", 1, 1, 1000);
  return std::make_shared<MakrisBlackPulse>(p);
}

// Reads the record or table named by `file`; reader errors become one
// InputError at excitation.file.
SampledSignal read_signal(const ConfigNode& s, const std::string& scene_dir, bool at2, std::string& path) {
  path = resolve_path(s.text("file"), scene_dir);
  try {
    return at2 ? read_peer_at2(path) : read_two_column_table(path);
  } catch (const InputError& e) {
    s.fail("file", e.what());
  }
}

std::shared_ptr<const Excitation> make_sampled(const ConfigNode& s, const std::string& scene_dir, bool at2) {
  std::string path;
  SampledSignal sig = read_signal(s, scene_dir, at2, path);
  std::string quantity = "acceleration";
  if (!at2) {
    quantity = s.choice("quantity", {"acceleration", "displacement"});
    const bool acc = quantity == "acceleration";
    const std::string units = acc ? s.choice("units", {"m/s^2", "g"}, "m/s^2")
                                  : s.choice("units", {"m", "mm"}, "m");
    const double factor = units == "g" ? standard_gravity : units == "mm" ? 1e-3 : 1.0;
    for (double& v : sig.value) v *= factor;
  }
  const bool displacement = quantity == "displacement";
  const double rec_t0 = sig.time.front(), rec_t1 = sig.time.back();

  // Time window in the record's own time, played from scene time `delay`.
  const double start = s.number("start", rec_t0, Range::closed(rec_t0, rec_t1));
  const double end = s.number("end", rec_t1, Range::closed(rec_t0, rec_t1));
  if (!(end > start)) s.fail("end", "must be later than start = " + fmt(start, 8) + " s");
  const double delay = s.number("delay", 0.0, Range::non_negative());
  sig = cut_window(sig, start, end);
  if (s.has("dt")) {
    const double dt = s.number("dt", Range::left_open(0.0, end - start));
    check_record_memory((end - start) / dt + 1.0, [&](const std::string& what) {
      s.fail("dt", "resampling " + fmt(end - start, 8) + " s at this step needs " + what);
    });
    sig = resample(sig, dt);
  }
  const bool has_scale = s.has("scale"), has_pga = s.has("scale_to_pga");
  if (has_scale && has_pga) s.fail("scale_to_pga", "give at most one of 'scale' and 'scale_to_pga'");
  std::vector<double> time(sig.time.size());
  for (std::size_t i = 0; i < time.size(); ++i) time[i] = sig.time[i] - start + delay;

  std::vector<double> accel;
  double v0 = 0.0, d0 = 0.0;
  std::ostringstream note;
  if (displacement) {
    std::vector<double> disp = sig.value;
    const double smoothing = s.number("smoothing", 0.0, Range::non_negative());
    if (smoothing > 0.0) disp = moving_average(time, disp, smoothing);
    accel = spline_acceleration(time, disp, v0);
    d0 = disp.front();
    note << "natural cubic spline through the displacement";
    if (smoothing > 0.0) note << " after a " << fmt(smoothing, 4) << " s moving average";
  } else {
    accel = sig.value;
    const std::string baseline = s.choice("baseline", {"none", "polynomial"}, "polynomial");
    if (baseline == "polynomial") {
      const int order = s.integer("baseline_order", 3, 2, 8);
      // Ending at rest where the table started is what a shake table must do,
      // so it is the default whenever the order allows the two constraints.
      const bool rest = s.choice("baseline_end", {"free", "rest"}, order >= 3 ? "rest" : "free") == "rest";
      if (rest && order < 3) s.fail("baseline_order", "baseline_end: rest needs baseline_order >= 3");
      if (static_cast<int>(time.size()) < 2 * order)
        s.fail("baseline_order", "the window holds " + std::to_string(time.size()) +
                                     " samples; a baseline of this order needs at least " +
                                     std::to_string(2 * order));
      accel = baseline_correct(time, accel, order, rest);
      note << "baseline: polynomial displacement of degree " << order << " removed"
           << (rest ? " (ends at rest)" : "");
    } else {
      note << "no baseline correction";
    }
  }
  double peak = 0.0;
  for (double a : accel) peak = std::max(peak, std::abs(a));
  double scale = 1.0;
  if (has_scale) scale = s.number("scale", finite_number());
  if (has_pga) {
    const double target = s.number("scale_to_pga", Range::positive());
    if (!(peak > 0.0)) s.fail("scale_to_pga", "the record has zero acceleration in the window");
    scale = target / peak;
  }
  for (double& a : accel) a *= scale;
  v0 *= scale;
  d0 *= scale;

  SampledExcitation probe(time, accel, v0, d0);
  std::ostringstream os;
  os << (at2 ? "record " : "table ") << path << " (" << quantity << ", " << time.size()
     << " samples): window [" << fmt(start, 4) << ", " << fmt(end, 4) << "] s played from t = "
     << fmt(delay, 4) << " s, scale " << fmt(scale, 4) << ", PGA " << fmt(probe.peak_acceleration(), 4)
     << " m/s^2 at t = " << fmt(probe.peak_acceleration_time(), 4) << " s, " << note.str()
     << "; final v = " << fmt(probe.sample_velocities().back(), 4) << " m/s, final d = "
     << fmt(probe.sample_displacements().back(), 4) << " m";
  return std::make_shared<SampledExcitation>(std::move(time), std::move(accel), v0, d0, os.str());
}

}  // namespace

std::shared_ptr<const Excitation> make_excitation(const ConfigNode& section, const std::string& scene_dir) {
  const std::string type =
      section.choice("type", {"none", "sine", "pulse_a", "pulse_b", "pulse_c", "record", "table"});
  if (type == "none") return std::make_shared<NoExcitation>();
  if (type == "sine") return make_sine(section);
  if (type == "pulse_a") return make_pulse(section, MakrisBlackPulse::Type::A);
  if (type == "pulse_b") return make_pulse(section, MakrisBlackPulse::Type::B);
  if (type == "pulse_c") return make_pulse(section, MakrisBlackPulse::Type::C);
  return make_sampled(section, scene_dir, type == "record");
}

}  // namespace seiche
