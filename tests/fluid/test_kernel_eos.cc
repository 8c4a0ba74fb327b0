// Unit tests: the smoothing kernels (cubic spline, Wendland C2) and the Tait
// equation of state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include "seiche/fluid/eos.h"
#include "seiche/fluid/kernel.h"

using seiche::fluid::Kernel2D;
using seiche::fluid::KernelType;

namespace {
const KernelType kKernels[2] = {KernelType::cubic_spline, KernelType::wendland_c2};
const char* name(KernelType t) { return t == KernelType::cubic_spline ? "cubic_spline" : "wendland_c2"; }
}  // namespace
using seiche::fluid::TaitEos;

TEST(Kernel, IntegratesToOne) {
  // Midpoint rule on a fine polar grid over the support.
  for (KernelType t : kKernels) {
    const Kernel2D k(0.002, t);
    const int n = 4000;
    const double dr = k.support() / n;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double r = (i + 0.5) * dr;
      sum += 2.0 * M_PI * r * k.value(r) * dr;
    }
    EXPECT_NEAR(sum, 1.0, 1e-6) << name(t);
  }
}

TEST(Kernel, LatticeSumIsOneAndGradientMomentIsMinusIdentity) {
  // sum_j V_j W(x - x_j) = 1 and sum_j V_j (x_j - x) (x) grad W = -I... written
  // with r_ij = x_i - x_j: sum_j V_j r_ij (x) grad_i W_ij = I, for the cubic
  // spline at h = 1.33 dx and Wendland C2 at 1.5 dx (at 1.33 dx its gradient
  // of a constant is 0.025 / dx at this point, at 1.5 dx 0.015 / dx).
  const double dx = 0.001;
  for (KernelType t : kKernels) {
    const bool wendland = t == KernelType::wendland_c2;
    const Kernel2D k((wendland ? 1.5 : 1.33) * dx, t);
    double s = 0.0, mxx = 0.0, mxy = 0.0, myy = 0.0, gx = 0.0, gy = 0.0;
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j) {
        const double x = i * dx + 0.3 * dx, y = j * dx - 0.1 * dx;  // off-lattice point
        const double r = std::hypot(x, y);
        s += dx * dx * k.value(r);
        const double f = k.derivative_over_r(r);
        mxx += dx * dx * x * x * f;
        mxy += dx * dx * x * y * f;
        myy += dx * dx * y * y * f;
        gx += dx * dx * x * f;
        gy += dx * dx * y * f;
      }
    EXPECT_NEAR(s, 1.0, 0.01) << name(t);
    EXPECT_NEAR(-mxx, 1.0, 0.03) << name(t);  // lattice sums are within ~2 %
    EXPECT_NEAR(-myy, 1.0, 0.03) << name(t);
    EXPECT_NEAR(mxy, 0.0, 1e-3) << name(t);
    EXPECT_NEAR(gx * dx, 0.0, wendland ? 0.02 : 5e-3) << name(t);  // gradient of a constant vanishes
    EXPECT_NEAR(gy * dx, 0.0, wendland ? 0.02 : 5e-3) << name(t);
  }
}

// At a particle of the square lattice (the hydrostatic start), the first
// moment of the kernel gradient at h = 1.33 dx is 1.45 % above the continuum
// value: the SPH pressure gradient of a linear pressure field reads 1.45 %
// high, so the water settles with a pressure gradient 1/1.0145 of rho g,
// and the floor pressure 1.43 % below the weight of the water, at every dx
// (docs/fluid.md, "The floor pressure"; measured -1.49 % at 1.5 mm).
TEST(Kernel, LatticeGradientMomentAtAParticleIsOnePointFourFivePercentHigh) {
  const double dx = 0.001;
  const Kernel2D k(1.33 * dx);
  double mxx = 0.0;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j) {
      if (i == 0 && j == 0) continue;
      const double x = i * dx, y = j * dx;
      mxx += dx * dx * x * x * k.derivative_over_r(std::hypot(x, y));
    }
  std::printf("lattice moment -sum V x^2 W'/r at h = 1.33 dx: %.5f\n", -mxx);
  EXPECT_NEAR(-mxx, 1.0145, 2e-4);
  // Wendland C2 at its own h = 1.5 dx: 0.9974 (and 0.9793 at 1.33 dx).
  for (const auto& [ratio, expected] : {std::pair<double, double>{1.5, 0.9974}, {1.33, 0.9793}}) {
    const Kernel2D w(ratio * dx, KernelType::wendland_c2);
    double m = 0.0;
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j)
        if (i != 0 || j != 0) m -= dx * dx * (i * dx) * (i * dx) * w.derivative_over_r(std::hypot(i * dx, j * dx));
    std::printf("Wendland C2 lattice moment at h = %.2f dx: %.5f\n", ratio, m);
    EXPECT_NEAR(m, expected, 2e-4);
  }
}

TEST(Kernel, DerivativeMatchesFiniteDifferenceAndCompactSupport) {
  for (KernelType t : kKernels) {
    const Kernel2D k(0.003, t);
    for (double q = 0.05; q < 1.99; q += 0.07) {
      const double r = q * k.h, e = 1e-8;
      const double fd = (k.value(r + e) - k.value(r - e)) / (2 * e);
      EXPECT_NEAR(k.derivative(r), fd, 1e-5 * std::abs(k.sigma / k.h)) << name(t) << " " << q;
      EXPECT_NEAR(k.derivative_over_r(r) * r, k.derivative(r), 1e-9 * std::abs(k.sigma / k.h)) << name(t) << " " << q;
      EXPECT_LE(k.derivative(r), 0.0);
    }
    EXPECT_EQ(k.value(2.0 * k.h), 0.0);
    EXPECT_EQ(k.derivative(2.0 * k.h + 1e-9), 0.0);
  }
  // Continuity at q = 1, where the cubic spline's two pieces meet.
  const Kernel2D c(0.003);
  EXPECT_NEAR(c.value(c.h * (1 - 1e-12)), c.value(c.h * (1 + 1e-12)), 1e-6);
  EXPECT_NEAR(Kernel2D(0.003).value(0.0), 15.0 / (7.0 * M_PI * 0.003 * 0.003) * 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(Kernel2D(0.003, KernelType::wendland_c2).value(0.0), 7.0 / (4.0 * M_PI * 0.003 * 0.003), 1e-9);
}

TEST(Eos, RoundTripAndHydrostatic) {
  const TaitEos eos(1000.0, 10.0, 7.0);
  EXPECT_DOUBLE_EQ(eos.stiffness(), 1000.0 * 100.0 / 7.0);
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  for (double p : {-5000.0, -10.0, 0.0, 981.0, 1.0e4, 5.0e4}) EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-8);
  for (double rho : {950.0, 1000.0, 1001.3, 1080.0}) EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-10);
  // gamma != 7 takes the pow() path.
  const TaitEos eos3(1000.0, 20.0, 3.0);
  EXPECT_NEAR(eos3.pressure(eos3.density(981.0)), 981.0, 1e-9);
  // Small compression: P ~ c0^2 (rho - rho0).
  EXPECT_NEAR(eos.pressure(1000.1), 100.0 * 0.1, 0.01);
  EXPECT_NEAR(eos.sound_speed(1000.0), 10.0, 1e-12);
}

TEST(Eos, InternalEnergyIsIntegralOfPOverRhoSquared) {
  // gamma = 1 (the isothermal limit, allowed by fluid.gamma) has its own
  // closed form; 1 + 1e-9 checks that the general one meets it.
  for (double gamma : {7.0, 1.0, 1.0 + 1e-9}) {
    const TaitEos eos(1000.0, 12.0, gamma);
    EXPECT_NEAR(eos.internal_energy(1000.0), 0.0, 1e-9);
    for (double rho : {980.0, 1010.0, 1040.0}) {
      const double e = 1e-4;
      const double de = (eos.internal_energy(rho + e) - eos.internal_energy(rho - e)) / (2 * e);
      EXPECT_NEAR(de, eos.pressure(rho) / (rho * rho), 1e-6) << "gamma " << gamma;
      EXPECT_GE(eos.internal_energy(rho), 0.0);  // minimum at rho0
      EXPECT_TRUE(std::isfinite(eos.internal_energy(rho)));
    }
  }
}
