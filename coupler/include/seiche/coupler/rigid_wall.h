// A rigid obstacle in the tank: a closed counter-clockwise polygon (a thin
// rectangle, a step, a ramp) that is fixed or moves with a prescribed
// motion, a translation and a rotation about a pivot. It implements coupling::Structure with zero compliance, so the
// invader block reduces to dx_i = g_i n_i for each invader (the particle is put
// back on the wall) and the multiplier lambda_i = k_i g_i is the wall's reaction.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "seiche/coupler/interfaces.h"

namespace seiche::coupling {

/// Prescribed motion of a rigid wall relative to the tank, a translation and
/// a rotation about a pivot with one time function:
///   s(t) = sin(omega t + phi) - sin(phi),  omega = 2 pi f,
///   d(t) = A s(t),  theta(t) = Theta s(t),
///   x(X, t) = P + d(t) + R(theta(t)) (X - P),
/// so the wall is at its given position at t = 0 (P the pivot at t = 0, X a
/// point of the wall then). Type "fixed" has s = 0.
struct RigidMotion {
  enum class Type { fixed, sine };
  Type type = Type::fixed;
  Vec2 amplitude{0.0, 0.0};  ///< A (m)
  double rotation = 0.0;     ///< Theta (rad, counter-clockwise)
  Vec2 pivot{0.0, 0.0};      ///< P (m): the rotation's centre and the moment's point, at t = 0
  double frequency = 0.0;    ///< f (Hz)
  double phase = 0.0;        ///< phi (rad)
  double s(double t) const;       ///< the time function (1)
  double s_dot(double t) const;   ///< 1/s
  double s_ddot(double t) const;  ///< 1/s^2
  Vec2 displacement(double t) const { return amplitude * s(t); }    ///< m
  Vec2 velocity(double t) const { return amplitude * s_dot(t); }    ///< m/s
  Vec2 acceleration(double t) const { return amplitude * s_ddot(t); }  ///< m/s^2
  /// Where the point X of the wall at t = 0 is at t (m).
  Vec2 place(const Vec2& X, double t) const { return place_at_s(X, s(t)); }
  /// The same where the time function has the value s (the tank check
  /// samples the motion's range so).
  Vec2 place_at_s(const Vec2& X, double s) const;
  /// The velocity (m/s) and acceleration (m/s^2) of the wall's point now at
  /// x, at time t.
  Vec2 velocity_at(const Vec2& x, double t) const;
  Vec2 acceleration_at(const Vec2& x, double t) const;
};

/// Counter-clockwise boundary nodes of a rectangle with lower-left corner
/// `corner` and `size` (m): nx equal edges along each horizontal side, ny along
/// each vertical one (2 (nx + ny) nodes, starting at the corner).
std::vector<Vec2> rectangle_outline(const Vec2& corner, const Vec2& size, int nx, int ny);

class RigidWall final : public Structure {
 public:
  /// `vertices`: closed polygon, counter-clockwise (m), at t = 0. Edges longer
  /// than `max_edge_length` (m) are split into equal parts (finer edges only
  /// refine the broad phase and the barriers; the contact is exact either way).
  RigidWall(std::string name, std::vector<Vec2> vertices, RigidMotion motion = {},
            double max_edge_length = std::numeric_limits<double>::infinity());
  /// Rectangle with lower-left corner `corner`, size (width, height) (m),
  /// rotated counter-clockwise by `angle` (rad) about that corner.
  static std::vector<Vec2> rectangle(const Vec2& corner, const Vec2& size, double angle = 0.0);

  std::string name() const override { return name_; }
  std::size_t n_boundary_nodes() const override { return reference_.size(); }
  const std::vector<BoundaryEdge>& boundary_edges() const override { return edges_; }
  Vec2 position_old(int node) const override { return motion_.place(reference_[node], t_old_); }
  Vec2 position(int node) const override { return motion_.place(reference_[node], t_new_); }
  Vec2 velocity(int node) const override { return motion_.velocity_at(position(node), t_new_); }
  Vec2 prescribed_acceleration(int node) const override { return motion_.acceleration_at(position(node), t_new_); }
  void solve_step(double t, double dt, const std::vector<NodalLoad>& loads) override;
  void compliance(const std::vector<NodalLoad>& loads, std::vector<Vec2>& du) const override;
  /// Its motion is prescribed and does not answer the load: the load it
  /// reports is the one at t + dt.
  LoadWeights load_weights(double) const override { return {0.0, 1.0}; }
  void accept_step() override;
  void save_state(StateArchive& out, const std::string& prefix) const override;
  void restore_state(const StateArchive& in, const std::string& prefix) override;

  const RigidMotion& motion() const { return motion_; }
  /// The pivot where it is now, in the trial state (m): the point the
  /// water's moment on the wall is taken about.
  Vec2 pivot() const { return motion_.pivot + motion_.displacement(t_new_); }
  /// Polygon corners at t = 0 (before any edge splitting).
  const std::vector<Vec2>& corners() const { return corners_; }

 private:
  std::string name_;
  std::vector<Vec2> corners_;
  std::vector<Vec2> reference_;  // boundary nodes at t = 0
  std::vector<BoundaryEdge> edges_;
  RigidMotion motion_;
  double t_old_ = 0.0, t_new_ = 0.0;  // the accepted and the trial state's times (s)
  bool solved_ = false;  // a solve_step since the last accept_step (the call order's check)
};

}  // namespace seiche::coupling
