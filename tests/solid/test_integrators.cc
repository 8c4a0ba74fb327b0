// Wilson-theta, Newmark and generalized-alpha on a single-degree-of-freedom
// oscillator u'' + omega^2 u = 0, driven through StepScheme exactly as the
// plate drives it (residual at the collocation point, Newton with the
// effective tangent). Reference: the amplification matrix written out
// independently here from the schemes' textbook equations (Bathe sec. 9.4;
// Chung and Hulbert 1993), its spectral radius and phase, and the closed form
// of the trapezoidal rule's period error.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "seiche/solid/time_integration.h"

using namespace seiche::solid;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Sdof {
  double omega = 2.0 * kPi;  // T = 1 s
  double zeta = 0.0;
};

// One step through StepScheme with a Newton loop (linear: one correction).
void step(const StepScheme& s, const Sdof& o, double dt, double& u, double& v, double& a) {
  using V = Eigen::VectorXd;
  V un(1), vn(1), an(1), X(1), us, vs, as;
  un << u; vn << v; an << a;
  s.predict(un, X);
  const StepCoefficients c = s.coefficients(dt);
  const double k = o.omega * o.omega, cd = 2.0 * o.zeta * o.omega;
  for (int it = 0; it < 3; ++it) {
    s.collocation_state(dt, un, vn, an, X, us, vs, as);
    const double r = as[0] + cd * vs[0] + k * us[0];
    X[0] -= r / (c.c_a + c.c_v * cd + c.c_u * k);
  }
  V u1, v1, a1;
  s.finish(dt, un, vn, an, X, u1, v1, a1);
  u = u1[0]; v = v1[0]; a = a1[0];
}

// Independent amplification matrix of the free undamped SDOF, state (u, v, a).
Eigen::Matrix3d reference_matrix(const IntegratorParams& p, double w, double dt) {
  Eigen::Matrix3d A;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d x0 = Eigen::Vector3d::Unit(j);
    const double u0 = x0[0], v0 = x0[1], a0 = x0[2];
    double u1, v1, a1;
    if (p.type == IntegratorType::wilson_theta) {
      // Bathe: (K + 6/tau^2 M) u_tau = M (6/tau^2 u + 6/tau v + 2 a), F = 0.
      const double th = p.theta, tau = th * dt, k = w * w;
      const double ut = (6 / (tau * tau) * u0 + 6 / tau * v0 + 2 * a0) / (k + 6 / (tau * tau));
      a1 = 6 / (th * th * th * dt * dt) * (ut - u0) - 6 / (th * th * dt) * v0 + (1 - 3 / th) * a0;
      v1 = v0 + dt / 2 * (a1 + a0);
      u1 = u0 + dt * v0 + dt * dt / 6 * (a1 + 2 * a0);
    } else {
      double am = 0, af = 0, beta = 0.25, gamma = 0.5;
      if (p.type == IntegratorType::generalized_alpha) {
        const double r = p.rho_inf;
        am = (2 * r - 1) / (r + 1);
        af = r / (r + 1);
        gamma = 0.5 - am + af;
        beta = 0.25 * (1 - am + af) * (1 - am + af);
      }
      // (1-am) a1 + am a0 + w^2 [(1-af) u1 + af u0] = 0, u1 = u0 + dt v0 + dt^2((1/2-beta) a0 + beta a1).
      const double k = w * w;
      const double upred = u0 + dt * v0 + dt * dt * (0.5 - beta) * a0;
      a1 = -(am * a0 + k * ((1 - af) * upred + af * u0)) / ((1 - am) + k * (1 - af) * beta * dt * dt);
      u1 = upred + beta * dt * dt * a1;
      v1 = v0 + dt * ((1 - gamma) * a0 + gamma * a1);
    }
    A.col(j) << u1, v1, a1;
  }
  return A;
}

// Principal (oscillating) eigenvalue of A: its period elongation and the
// algorithmic damping ratio.
void spectral(const Eigen::Matrix3d& A, double w, double dt, double& period_elongation, double& damping,
              double& radius) {
  Eigen::EigenSolver<Eigen::Matrix3d> es(A);
  std::complex<double> best(0, 0);
  radius = 0;
  for (int i = 0; i < 3; ++i) {
    radius = std::max(radius, std::abs(es.eigenvalues()[i]));
    if (std::abs(es.eigenvalues()[i].imag()) > std::abs(best.imag())) best = es.eigenvalues()[i];
  }
  const double phase = std::abs(std::arg(best));
  period_elongation = w * dt / phase - 1.0;
  damping = -std::log(std::abs(best)) / phase;
}

IntegratorParams make(IntegratorType t) {
  IntegratorParams p;
  p.type = t;
  return p;
}

class Schemes : public ::testing::TestWithParam<IntegratorType> {};

}  // namespace

TEST_P(Schemes, AmplificationMatrixMatchesIndependentDerivation) {
  const IntegratorParams p = make(GetParam());
  const StepScheme s(p);
  const Sdof o;
  for (double ratio : {0.01, 0.1, 0.5, 2.0, 100.0}) {
    const double dt = ratio * 2 * kPi / o.omega;
    const Eigen::Matrix3d Aref = reference_matrix(p, o.omega, dt);
    for (int j = 0; j < 3; ++j) {
      double u = j == 0, v = j == 1, a = j == 2;
      step(s, o, dt, u, v, a);
      EXPECT_NEAR(u, Aref(0, j), 1e-9 * (1 + std::abs(Aref(0, j)))) << "dt/T " << ratio;
      EXPECT_NEAR(v, Aref(1, j), 1e-9 * (1 + std::abs(Aref(1, j)))) << "dt/T " << ratio;
      EXPECT_NEAR(a, Aref(2, j), 1e-9 * (1 + std::abs(Aref(2, j)))) << "dt/T " << ratio;
    }
  }
}

// The measured free vibration (period from zero crossings, decay of the
// amplitude over 20 cycles) against the amplification matrix's eigenvalue.
TEST_P(Schemes, PeriodElongationAndAmplitudeDecayAgainstTheory) {
  const IntegratorParams p = make(GetParam());
  const StepScheme s(p);
  const Sdof o;
  const double T = 1.0;
  for (double ratio : {0.02, 0.05, 0.1}) {
    const double dt = ratio * T;
    double pe, xi, rad;
    spectral(reference_matrix(p, o.omega, dt), o.omega, dt, pe, xi, rad);
    double u = 1, v = 0, a = -o.omega * o.omega;
    std::vector<double> ups;  // upward zero crossings
    double t = 0, e0 = 0.5 * o.omega * o.omega, e_end = e0;
    const int n = static_cast<int>(std::round(40.0 / ratio));
    for (int i = 0; i < n; ++i) {
      const double u_old = u;
      step(s, o, dt, u, v, a);
      t += dt;
      if (u_old < 0 && u >= 0) ups.push_back(t - dt + dt * (-u_old) / (u - u_old));
    }
    e_end = 0.5 * v * v + 0.5 * o.omega * o.omega * u * u;
    ASSERT_GE(ups.size(), 30u);
    const double period = (ups.back() - ups.front()) / (ups.size() - 1);
    EXPECT_NEAR(period / T - 1.0, pe, 2e-3 * ratio + 1e-4) << "dt/T " << ratio;
    // Energy after ~40 periods: exp(-2 xi omega_bar t) (sampled at any phase,
    // so allow the oscillation of the discrete energy: a few xi.)
    const double cycles = t / (T * (1 + pe));
    const double expected = std::exp(-4.0 * kPi * xi * cycles);
    EXPECT_NEAR(e_end / e0, expected, 0.05 * expected + 0.02) << "dt/T " << ratio;
    if (GetParam() == IntegratorType::newmark) {
      const double W = o.omega * dt;
      EXPECT_NEAR(pe, W / (2 * std::atan(W / 2)) - 1.0, 1e-12);
      EXPECT_NEAR(xi, 0.0, 1e-12);
    } else {
      EXPECT_GT(xi, 0.0);  // both dissipate a little
    }
  }
}

TEST_P(Schemes, SecondOrderConvergence) {
  const StepScheme s(make(GetParam()));
  const Sdof o;
  std::vector<double> err;
  for (int n : {20, 40, 80, 160}) {
    const double dt = 1.0 / n;
    double u = 1, v = 0, a = -o.omega * o.omega;
    for (int i = 0; i < 2 * n; ++i) step(s, o, dt, u, v, a);  // two periods
    err.push_back(std::abs(u - std::cos(o.omega * 2.0)) + std::abs(v + o.omega * std::sin(o.omega * 2.0)) / o.omega);
  }
  for (std::size_t i = 1; i < err.size(); ++i) {
    const double order = std::log2(err[i - 1] / err[i]);
    EXPECT_NEAR(order, 2.0, 0.15) << "refinement " << i;
  }
}

TEST_P(Schemes, StableAtHundredPeriodsPerStep) {
  const IntegratorParams p = make(GetParam());
  const StepScheme s(p);
  const Sdof o;
  const double dt = 100.0;
  double pe, xi, rad;
  spectral(reference_matrix(p, o.omega, dt), o.omega, dt, pe, xi, rad);
  EXPECT_LE(rad, 1.0 + 1e-12);
  // The state (u, v dt, a dt^2) must not grow over 200 steps.
  double u = 1, v = 0, a = -o.omega * o.omega;
  auto norm = [&] { return std::sqrt(u * u + v * v * dt * dt + a * a * dt * dt * dt * dt); };
  const double n0 = norm();
  double nmax = 0;
  for (int i = 0; i < 200; ++i) {
    step(s, o, dt, u, v, a);
    nmax = std::max(nmax, norm());
  }
  EXPECT_TRUE(std::isfinite(u) && std::isfinite(v) && std::isfinite(a));
  EXPECT_LE(norm(), n0);
  EXPECT_LE(nmax, 10 * n0);  // bounded transient, no growth
  if (GetParam() == IntegratorType::generalized_alpha) {
    EXPECT_NEAR(rad, 0.8, 0.015);  // approaching rho_inf = 0.8
    double pe2, xi2, rad2;
    spectral(reference_matrix(p, o.omega, 1e5), o.omega, 1e5, pe2, xi2, rad2);
    EXPECT_NEAR(rad2, 0.8, 1e-3);
  }
  if (GetParam() == IntegratorType::newmark) {
    EXPECT_NEAR(rad, 1.0, 1e-9);
  }
  if (GetParam() == IntegratorType::wilson_theta) {
    EXPECT_LT(rad, 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Solid, Schemes,
                         ::testing::Values(IntegratorType::wilson_theta, IntegratorType::newmark,
                                           IntegratorType::generalized_alpha),
                         [](const auto& info) {
                           switch (info.param) {
                             case IntegratorType::wilson_theta: return std::string("WilsonTheta");
                             case IntegratorType::newmark: return std::string("Newmark");
                             default: return std::string("GeneralizedAlpha");
                           }
                         });
