// Rigid wall: prescribed motion, zero compliance (rigid_wall.h).
#include "seiche/coupler/rigid_wall.h"

#include <cmath>

#include "seiche/core/errors.h"
#include "seiche/core/state.h"
#include "seiche/coupler/geometry.h"

namespace seiche::coupling {

double RigidMotion::s(double t) const {
  if (type == Type::fixed) return 0.0;
  return std::sin(2.0 * M_PI * frequency * t + phase) - std::sin(phase);
}

double RigidMotion::s_dot(double t) const {
  if (type == Type::fixed) return 0.0;
  const double w = 2.0 * M_PI * frequency;
  return w * std::cos(w * t + phase);
}

double RigidMotion::s_ddot(double t) const {
  if (type == Type::fixed) return 0.0;
  const double w = 2.0 * M_PI * frequency;
  return -w * w * std::sin(w * t + phase);
}

namespace {
Vec2 perp(const Vec2& r) { return Vec2(-r.y(), r.x()); }  // the z axis crossed with r
}  // namespace

Vec2 RigidMotion::place_at_s(const Vec2& X, double st) const {
  const Vec2 r = X - pivot;
  if (rotation == 0.0) return X + amplitude * st;
  const double c = std::cos(rotation * st), sn = std::sin(rotation * st);
  return pivot + amplitude * st + Vec2(c * r.x() - sn * r.y(), sn * r.x() + c * r.y());
}

Vec2 RigidMotion::velocity_at(const Vec2& x, double t) const {
  // v = A s' + Theta s' ez x r, r from the pivot where it is now.
  const Vec2 r = x - pivot - displacement(t);
  return s_dot(t) * (amplitude + rotation * perp(r));
}

Vec2 RigidMotion::acceleration_at(const Vec2& x, double t) const {
  // a = A s'' + Theta s'' ez x r - (Theta s')^2 r.
  const Vec2 r = x - pivot - displacement(t);
  const double w = rotation * s_dot(t);
  return s_ddot(t) * (amplitude + rotation * perp(r)) - w * w * r;
}

RigidWall::RigidWall(std::string name, std::vector<Vec2> vertices, RigidMotion motion,
                     double max_edge_length)
    : name_(std::move(name)), corners_(std::move(vertices)), motion_(motion) {
  SEICHE_CHECK(corners_.size() >= 3, "rigid wall '" + name_ + "' needs at least 3 vertices");
  SEICHE_CHECK(polygon_signed_area(corners_) > 0.0,
               "rigid wall '" + name_ + "' vertices must be counter-clockwise");
  SEICHE_CHECK(max_edge_length > 0.0, "max_edge_length must be positive");
  for (std::size_t k = 0; k < corners_.size(); ++k) {
    const Vec2& a = corners_[k];
    const Vec2& b = corners_[(k + 1) % corners_.size()];
    const double len = (b - a).norm();
    SEICHE_CHECK(len > 0.0, "rigid wall '" + name_ + "' has two equal consecutive vertices");
    const int parts = std::isfinite(max_edge_length)
                          ? std::max(1, static_cast<int>(std::ceil(len / max_edge_length - 1e-9)))
                          : 1;
    for (int p = 0; p < parts; ++p) reference_.push_back(a + (b - a) * (double(p) / parts));
  }
  const int n = static_cast<int>(reference_.size());
  for (int k = 0; k < n; ++k) edges_.push_back({k, (k + 1) % n});
}

std::vector<Vec2> RigidWall::rectangle(const Vec2& corner, const Vec2& size, double angle) {
  const Vec2 ex(std::cos(angle), std::sin(angle)), ey(-std::sin(angle), std::cos(angle));
  return {corner, corner + size.x() * ex, corner + size.x() * ex + size.y() * ey,
          corner + size.y() * ey};
}

std::vector<Vec2> rectangle_outline(const Vec2& corner, const Vec2& size, int nx, int ny) {
  SEICHE_CHECK(nx >= 1 && ny >= 1, "a rectangle outline needs at least one edge per side");
  std::vector<Vec2> p;
  const double w = size.x(), h = size.y();
  for (int i = 0; i < nx; ++i) p.push_back(corner + Vec2(w * i / nx, 0.0));
  for (int j = 0; j < ny; ++j) p.push_back(corner + Vec2(w, h * j / ny));
  for (int i = nx; i > 0; --i) p.push_back(corner + Vec2(w * i / nx, h));
  for (int j = ny; j > 0; --j) p.push_back(corner + Vec2(0.0, h * j / ny));
  return p;
}

void RigidWall::solve_step(double t, double dt, const std::vector<NodalLoad>&) {
  // The motion is prescribed: loads change nothing (they are the wall's reaction).
  t_new_ = t + dt;
  solved_ = true;
}

void RigidWall::compliance(const std::vector<NodalLoad>&, std::vector<Vec2>& du) const {
  du.assign(reference_.size(), Vec2::Zero());
}

void RigidWall::accept_step() {
  // Call order (interfaces.h): a step is solved before it is accepted.
  if (!solved_)
    throw RunError("rigid wall '" + name_ + "': accept_step() without a solve_step() since the last accept (call order, interfaces.h)");
  t_old_ = t_new_;
  solved_ = false;
}

void RigidWall::save_state(StateArchive& out, const std::string& p) const {
  out.put(p + "motion_time", std::vector<double>{t_old_, t_new_});
}

void RigidWall::restore_state(const StateArchive& in, const std::string& p) {
  const std::vector<double>& m = in.get(p + "motion_time", 2);
  t_old_ = m[0], t_new_ = m[1];
  solved_ = false;
}

}  // namespace seiche::coupling
