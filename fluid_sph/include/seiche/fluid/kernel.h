// Smoothing kernels in 2D, both of support 2h, with q = r/h (docs/fluid.md,
// "The kernel"):
//
// Cubic spline (M4; Monaghan & Lattanzio 1985; the seed paper's Eq. 9):
//   W(q) = sigma * { 2/3 - q^2 + q^3/2      0 <= q < 1
//                  { (2 - q)^3 / 6          1 <= q < 2,   sigma = 15 / (7 pi h^2)
//
// Wendland C2 (Wendland 1995, in the 2-D form with support 2h):
//   W(q) = sigma * (1 - q/2)^4 (1 + 2 q)    0 <= q < 2,   sigma = 7 / (4 pi h^2)
// whose Fourier transform is positive, so a water at rest does not collapse
// into pairs of particles (Dehnen & Aly 2012), where the cubic spline's does
// when little dissipation holds it.
//
// Both are 0 for q >= 2 and integrate to 1 over the plane.
#pragma once

#include <cmath>

namespace seiche::fluid {

enum class KernelType { cubic_spline, wendland_c2 };

struct Kernel2D {
  KernelType type = KernelType::cubic_spline;
  double h = 1.0;        ///< smoothing length (m)
  double sigma = 0.0;    ///< normalisation (1/m^2)
  double inv_h = 1.0;    ///< 1/h (1/m)

  Kernel2D() = default;
  explicit Kernel2D(double h_, KernelType t = KernelType::cubic_spline)
      : type(t),
        h(h_),
        sigma(t == KernelType::cubic_spline ? 15.0 / (7.0 * M_PI * h_ * h_) : 7.0 / (4.0 * M_PI * h_ * h_)),
        inv_h(1.0 / h_) {}

  /// Support radius 2h (m).
  double support() const { return 2.0 * h; }

  /// W and (dW/dr)/r (finite at r = 0) at distance r < 2h of the kernel of
  /// type T: the one place either kernel is written; the force pass calls it
  /// with T fixed at compile time.
  template <KernelType T>
  void evaluate(double r, double& w, double& fr) const {
    const double q = r * inv_h;
    if constexpr (T == KernelType::cubic_spline) {
      if (q < 1.0) {
        w = sigma * (2.0 / 3.0 - q * q + 0.5 * q * q * q);
        fr = sigma * inv_h * inv_h * (-2.0 + 1.5 * q);
      } else {
        const double s = 2.0 - q;
        w = sigma * s * s * s / 6.0;
        fr = -0.5 * sigma * inv_h * s * s / r;
      }
    } else {
      const double s = 1.0 - 0.5 * q;
      const double s3 = s * s * s;
      w = sigma * s3 * s * (1.0 + 2.0 * q);
      fr = -5.0 * sigma * inv_h * inv_h * s3;
    }
  }

  void evaluate(double r, double& w, double& fr) const {
    if (r >= support()) {
      w = fr = 0.0;
      return;
    }
    if (type == KernelType::cubic_spline) evaluate<KernelType::cubic_spline>(r, w, fr);
    else evaluate<KernelType::wendland_c2>(r, w, fr);
  }

  /// W(r) (1/m^2), r >= 0 in m.
  double value(double r) const {
    double w, fr;
    evaluate(r, w, fr);
    return w;
  }

  /// dW/dr (1/m^3); grad_i W_ij = dW/dr(|r_ij|) * r_ij / |r_ij| with r_ij = x_i - x_j.
  double derivative(double r) const { return derivative_over_r(r) * r; }

  /// dW/dr / r (1/m^4), finite at r = 0; multiply by r_ij to get grad_i W_ij.
  double derivative_over_r(double r) const {
    double w, fr;
    evaluate(r, w, fr);
    return fr;
  }
};

/// The default h / dx of each kernel: 1.33 for the cubic spline (the
/// paper's), 1.5 for Wendland C2, whose gradient sums need the wider support
/// (docs/fluid.md, "The kernel").
constexpr double default_smoothing_ratio(KernelType t) { return t == KernelType::cubic_spline ? 1.33 : 1.5; }

}  // namespace seiche::fluid
