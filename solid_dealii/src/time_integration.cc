#include "seiche/solid/time_integration.h"

#include <sstream>

namespace seiche::solid {

StepScheme::StepScheme(const IntegratorParams& p) : p_(p) {
  switch (p_.type) {
    case IntegratorType::wilson_theta:
      break;
    case IntegratorType::newmark:
      alpha_m_ = alpha_f_ = 0.0;
      beta_ = 0.25;
      gamma_ = 0.5;
      break;
    case IntegratorType::generalized_alpha: {
      const double r = p_.rho_inf;
      alpha_m_ = (2.0 * r - 1.0) / (r + 1.0);
      alpha_f_ = r / (r + 1.0);
      gamma_ = 0.5 - alpha_m_ + alpha_f_;
      const double s = 1.0 - alpha_m_ + alpha_f_;
      beta_ = 0.25 * s * s;
      break;
    }
  }
}

StepCoefficients StepScheme::coefficients(double dt) const {
  StepCoefficients c;
  if (p_.type == IntegratorType::wilson_theta) {
    const double tau = p_.theta * dt;
    c.c_u = 1.0;
    c.c_v = 3.0 / tau;
    c.c_a = 6.0 / (tau * tau);
    // Bathe's linear extrapolation of the load to t + theta dt.
    c.w_old = 1.0 - p_.theta;
    c.w_new = p_.theta;
    c.du_new_dX = 1.0 / (p_.theta * p_.theta * p_.theta);
  } else {
    c.c_u = 1.0 - alpha_f_;
    c.c_v = (1.0 - alpha_f_) * gamma_ / (beta_ * dt);
    c.c_a = (1.0 - alpha_m_) / (beta_ * dt * dt);
    c.w_old = alpha_f_;
    c.w_new = 1.0 - alpha_f_;
    c.du_new_dX = 1.0;
  }
  return c;
}

void StepScheme::collocation_state(double dt, const Vector& u_n, const Vector& v_n, const Vector& a_n,
                                   const Vector& X, Vector& u_star, Vector& v_star,
                                   Vector& a_star) const {
  if (p_.type == IntegratorType::wilson_theta) {
    const double tau = p_.theta * dt;
    u_star = X;
    a_star = (6.0 / (tau * tau)) * (X - u_n) - (6.0 / tau) * v_n - 2.0 * a_n;
    v_star = (3.0 / tau) * (X - u_n) - 2.0 * v_n - (0.5 * tau) * a_n;
    return;
  }
  const Vector a_new = (X - u_n - dt * v_n - (dt * dt * (0.5 - beta_)) * a_n) / (beta_ * dt * dt);
  const Vector v_new = v_n + dt * ((1.0 - gamma_) * a_n + gamma_ * a_new);
  u_star = (1.0 - alpha_f_) * X + alpha_f_ * u_n;
  v_star = (1.0 - alpha_f_) * v_new + alpha_f_ * v_n;
  a_star = (1.0 - alpha_m_) * a_new + alpha_m_ * a_n;
}

void StepScheme::finish(double dt, const Vector& u_n, const Vector& v_n, const Vector& a_n,
                        const Vector& X, Vector& u_new, Vector& v_new, Vector& a_new) const {
  if (p_.type == IntegratorType::wilson_theta) {
    const double tau = p_.theta * dt;
    const Vector a_theta = (6.0 / (tau * tau)) * (X - u_n) - (6.0 / tau) * v_n - 2.0 * a_n;
    a_new = a_n + (a_theta - a_n) / p_.theta;
    v_new = v_n + (0.5 * dt) * (a_new + a_n);
    u_new = u_n + dt * v_n + (dt * dt / 6.0) * (a_new + 2.0 * a_n);
    return;
  }
  a_new = (X - u_n - dt * v_n - (dt * dt * (0.5 - beta_)) * a_n) / (beta_ * dt * dt);
  v_new = v_n + dt * ((1.0 - gamma_) * a_n + gamma_ * a_new);
  u_new = X;
}

std::string StepScheme::describe() const {
  std::ostringstream os;
  switch (p_.type) {
    case IntegratorType::wilson_theta: os << "Wilson-theta (theta = " << p_.theta << ")"; break;
    case IntegratorType::newmark: os << "Newmark average acceleration (beta = 1/4, gamma = 1/2)"; break;
    case IntegratorType::generalized_alpha:
      os << "generalized-alpha (rho_inf = " << p_.rho_inf << ", alpha_m = " << alpha_m_
         << ", alpha_f = " << alpha_f_ << ", beta = " << beta_ << ", gamma = " << gamma_ << ")";
      break;
  }
  return os.str();
}

}  // namespace seiche::solid
