// Fakes that drive the coupler without either real solver:
//   ScriptedParticles  ballistic particles under gravity (optionally joined by
//                      linear springs with dashpots), kick-drift-kick like fluid_sph
//   ScriptedStructure  boundary nodes whose old and trial positions are set by hand
//   SpringStructure    a boundary whose nodes are held by a linear spring
//                      network with a known stiffness K (2n x 2n): trial
//                      displacement u = K^-1 (loads), compliance = K^-1
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <limits>
#include <vector>

#include "seiche/core/errors.h"
#include "seiche/coupler/interfaces.h"

namespace seiche::coupling::testing {

class ScriptedParticles final : public ParticleSystem {
 public:
  struct Spring {
    int i = 0, j = 0;
    double k = 0.0;     // N/m per m
    double rest = 0.0;  // m
    double c = 0.0;     // dashpot, N s/m per m
  };
  std::vector<Vec2> x, x_old, v, f_ext, acc;
  std::vector<double> m;
  std::vector<Spring> springs;
  std::vector<Barrier> barriers;
  Vec2 gravity{0.0, -9.81};
  double dt_limit = std::numeric_limits<double>::infinity();
  /// Scripted wall loads: barrier_loads() returns wall_load_script[k] after
  /// k force passes (end_step or redo_final_pass), the last entry after that;
  /// empty: no wall loads.
  std::vector<std::vector<BarrierLoad>> wall_load_script;
  int force_passes = 0, redo_calls = 0;
  int threads = 1;  // n_threads(): the coupler's loops over the particles

  void add(const Vec2& pos, const Vec2& vel, double mass) {
    x.push_back(pos);
    x_old.push_back(pos);
    v.push_back(vel);
    m.push_back(mass);
    f_ext.push_back(Vec2::Zero());
    acc.clear();  // recomputed on the next step
  }
  std::size_t n_particles() const override { return x.size(); }
  int n_threads() const override { return threads; }
  const std::vector<Vec2>& positions_old() const override { return x_old; }
  const std::vector<Vec2>& positions() const override { return x; }
  const std::vector<Vec2>& velocities() const override { return v; }
  const std::vector<double>& masses() const override { return m; }
  // Internal accelerations only (gravity, springs); the external force of a
  // step enters that step's final kick only, as in fluid_sph.
  void compute_acc() {
    acc.assign(x.size(), gravity);
    for (const Spring& s : springs) {
      const Vec2 d = x[s.j] - x[s.i];
      const double len = d.norm();
      const Vec2 e = d / len;
      const double f = s.k * (len - s.rest) + s.c * e.dot(v[s.j] - v[s.i]);
      acc[s.i] += f * e / m[s.i];
      acc[s.j] -= f * e / m[s.j];
    }
  }
  void begin_step(double, double dt) override {
    if (acc.size() != x.size()) compute_acc();
    x_old = x;
    for (std::size_t i = 0; i < x.size(); ++i) {
      v[i] += 0.5 * dt * acc[i];
      x[i] += dt * v[i];
      f_ext[i].setZero();
    }
  }
  void correct(std::size_t i, const Vec2& dx, const Vec2& dv) override {
    x[i] += dx;
    v[i] += dv;
  }
  void add_force(std::size_t i, const Vec2& f) override { f_ext[i] += f; }
  void set_barriers(const std::vector<Barrier>& b) override { barriers = b; }
  void end_step(double, double dt) override {
    compute_acc();
    for (std::size_t i = 0; i < x.size(); ++i) v[i] += 0.5 * dt * (acc[i] + f_ext[i] / m[i]);
    ++force_passes;
  }
  bool redo_final_pass(double, double) override {
    ++redo_calls;
    ++force_passes;
    return true;
  }
  const std::vector<BarrierLoad>& barrier_loads() const override {
    static const std::vector<BarrierLoad> none;
    if (wall_load_script.empty()) return none;
    const std::size_t k = std::min<std::size_t>(force_passes, wall_load_script.size() - 1);
    return wall_load_script[k];
  }
  double stable_dt() const override { return dt_limit; }
  double total_mass() const {
    double s = 0.0;
    for (double mi : m) s += mi;
    return s;
  }
  /// Kinetic + gravitational + spring energy (J/m), potential zero at y = 0.
  double energy() const {
    double e = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
      e += 0.5 * m[i] * v[i].squaredNorm() - m[i] * gravity.dot(x[i]);
    for (const Spring& s : springs) {
      const double stretch = (x[s.j] - x[s.i]).norm() - s.rest;
      e += 0.5 * s.k * stretch * stretch;
    }
    return e;
  }
};

/// A closed boundary whose old and trial node positions are set directly.
class ScriptedStructure final : public Structure {
 public:
  std::string label = "scripted";
  std::vector<Vec2> x_old, x_new;
  std::vector<BoundaryEdge> edges;
  /// Closed loop through the given nodes in order (counter-clockwise).
  explicit ScriptedStructure(std::vector<Vec2> nodes) : x_old(nodes), x_new(std::move(nodes)) {
    const int n = static_cast<int>(x_old.size());
    for (int k = 0; k < n; ++k) edges.push_back({k, (k + 1) % n});
  }
  std::string name() const override { return label; }
  std::size_t n_boundary_nodes() const override { return x_new.size(); }
  const std::vector<BoundaryEdge>& boundary_edges() const override { return edges; }
  Vec2 position_old(int k) const override { return x_old[k]; }
  Vec2 position(int k) const override { return x_new[k]; }
  Vec2 velocity(int) const override { return Vec2::Zero(); }
  void solve_step(double, double, const std::vector<NodalLoad>&) override {}
  void compliance(const std::vector<NodalLoad>&, std::vector<Vec2>& du) const override {
    du.assign(x_new.size(), Vec2::Zero());
  }
  LoadWeights load_weights(double) const override { return {0.0, 1.0}; }  // it ignores loads
  void accept_step() override { x_old = x_new; }
};

/// Boundary nodes on linear springs: K u = f (quasi-static, no inertia).
class SpringStructure final : public Structure {
 public:
  std::vector<Vec2> reference;
  std::vector<BoundaryEdge> edges;
  Eigen::MatrixXd K;  // 2n x 2n, SPD; dof 2k + d is node k, direction d
  Eigen::VectorXd u_old, u_new;
  std::vector<NodalLoad> last_loads;
  int n_solves = 0;
  LoadWeights weights;  // what load_weights() answers (default: the load at t + dt)

  SpringStructure(std::vector<Vec2> nodes, Eigen::MatrixXd stiffness)
      : reference(std::move(nodes)), K(std::move(stiffness)) {
    const int n = static_cast<int>(reference.size());
    for (int k = 0; k < n; ++k) edges.push_back({k, (k + 1) % n});
    u_old = Eigen::VectorXd::Zero(2 * n);
    u_new = u_old;
  }
  Eigen::VectorXd to_vector(const std::vector<NodalLoad>& loads) const {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(K.rows());
    for (const NodalLoad& l : loads) {
      f(2 * l.node) += l.force.x();
      f(2 * l.node + 1) += l.force.y();
    }
    return f;
  }
  std::string name() const override { return "springs"; }
  std::size_t n_boundary_nodes() const override { return reference.size(); }
  const std::vector<BoundaryEdge>& boundary_edges() const override { return edges; }
  Vec2 position_old(int k) const override { return reference[k] + u_old.segment<2>(2 * k); }
  Vec2 position(int k) const override { return reference[k] + u_new.segment<2>(2 * k); }
  Vec2 velocity(int) const override { return Vec2::Zero(); }
  Vec2 undeformed_position(int k) const override { return reference[k]; }
  void solve_step(double, double, const std::vector<NodalLoad>& loads) override {
    u_new = K.ldlt().solve(to_vector(loads));
    last_loads = loads;
    ++n_solves;
    solved = true;
  }
  void compliance(const std::vector<NodalLoad>& loads, std::vector<Vec2>& du) const override {
    const Eigen::VectorXd d = K.ldlt().solve(to_vector(loads));
    du.resize(reference.size());
    for (std::size_t k = 0; k < reference.size(); ++k) du[k] = d.segment<2>(2 * k);
  }
  LoadWeights load_weights(double) const override { return weights; }
  void accept_step() override {
    if (!solved) throw RunError("springs: accept_step() without a solve_step()");
    u_old = u_new;
    solved = false;
  }
  bool solved = false;
};

}  // namespace seiche::coupling::testing
