// A structure held in place while the water settles before t = 0
// (fluid.settle_time): the water's walls and its contact see it, and it
// does not answer the water's load (zero compliance, as a rigid wall). With
// coupling.bend_in it is bent from its undeformed shape into the one the run
// starts from, along
//   x(s) = X + b(s) (x0 - X),   b(s) = 10 s^3 - 15 s^4 + 6 s^5,
// s = t / T the fraction of the bending time T (half the settling), so it
// starts and stops at rest and without a jump of acceleration, and is then
// held at x0 for the rest of the settling.
#pragma once

#include <vector>

#include "seiche/coupler/interfaces.h"

namespace seiche::coupling {

class HeldStructure final : public Structure {
 public:
  /// `bend_time` > 0: bent in over that long (s); 0: held where `s` starts.
  HeldStructure(const Structure& s, double bend_time);

  /// The trial state at settling time t (s), where solve_step(t0, dt) puts
  /// it for t = t0 + dt; accept_step() makes it the accepted one.
  void move_to(double t);

  std::string name() const override { return s_.name(); }
  std::size_t n_boundary_nodes() const override { return x_.size(); }
  const std::vector<BoundaryEdge>& boundary_edges() const override { return s_.boundary_edges(); }
  Vec2 position_old(int node) const override { return x_old_[node]; }
  Vec2 position(int node) const override { return x_[node]; }
  Vec2 velocity(int node) const override { return v_[node]; }
  Vec2 prescribed_acceleration(int node) const override { return a_[node]; }
  /// The shape it is bent in from (where it starts, if only held).
  Vec2 undeformed_position(int node) const override { return x_ref_[node]; }
  /// Moves to t + dt, whatever the loads: it does not answer them.
  void solve_step(double t, double dt, const std::vector<NodalLoad>& loads) override;
  void compliance(const std::vector<NodalLoad>& loads, std::vector<Vec2>& du) const override;
  LoadWeights load_weights(double) const override { return {0.0, 1.0}; }
  void accept_step() override;

 private:
  const Structure& s_;
  double bend_time_;
  std::vector<Vec2> x_ref_, x_start_;  // undeformed, and where the run starts
  std::vector<Vec2> x_old_, x_, v_, a_;
  bool solved_ = false;
};

}  // namespace seiche::coupling
