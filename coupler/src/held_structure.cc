// HeldStructure: a structure held, or bent in, while the water settles.
#include "seiche/coupler/held_structure.h"

#include <algorithm>

#include "seiche/core/errors.h"

namespace seiche::coupling {

HeldStructure::HeldStructure(const Structure& s, double bend_time) : s_(s), bend_time_(bend_time) {
  const std::size_t n = s.n_boundary_nodes();
  x_ref_.resize(n);
  x_start_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int q = static_cast<int>(k);
    x_start_[k] = s.position(q);
    x_ref_[k] = bend_time > 0.0 ? s.undeformed_position(q) : x_start_[k];
  }
  v_.assign(n, Vec2::Zero());
  a_.assign(n, Vec2::Zero());
  x_ = x_ref_;
  x_old_ = x_;
}

void HeldStructure::move_to(double t) {
  double b = 1.0, rate = 0.0, accel = 0.0;  // b(s), db/dt, d2b/dt2
  if (bend_time_ > 0.0 && t < bend_time_) {
    const double T = bend_time_, s = std::max(t, 0.0) / T;
    b = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    rate = 30.0 * s * s * (1.0 - s) * (1.0 - s) / T;
    accel = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (T * T);
  }
  for (std::size_t k = 0; k < x_.size(); ++k) {
    const Vec2 d = x_start_[k] - x_ref_[k];
    x_[k] = b == 1.0 ? x_start_[k] : x_ref_[k] + b * d;
    v_[k] = rate * d;
    a_[k] = accel * d;
  }
}

void HeldStructure::solve_step(double t, double dt, const std::vector<NodalLoad>&) {
  move_to(t + dt);
  solved_ = true;
}

void HeldStructure::accept_step() {
  if (!solved_) throw RunError("held structure '" + name() + "': accept_step() without a solve_step()");
  x_old_ = x_;
  solved_ = false;
}

void HeldStructure::compliance(const std::vector<NodalLoad>&, std::vector<Vec2>& du) const {
  du.assign(x_.size(), Vec2::Zero());
}

}  // namespace seiche::coupling
