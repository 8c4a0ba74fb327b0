// PlateSystem as a coupling::Structure: the boundary nodes (counter-clockwise
// around the plate's outline), their motion, one step under the coupler's
// nodal loads, and the compliance through the factorised effective tangent.
#include <cmath>

#include "plate_impl.h"
#include "seiche/core/errors.h"

namespace seiche::solid {

namespace {

Vec nodal_load_vector(const PlateSystem::Impl& m, const std::vector<coupling::NodalLoad>& loads) {
  Vec f = Vec::Zero(m.n_eq);
  const int nb = static_cast<int>(m.boundary_nodes.size());
  for (const auto& l : loads) {
    if (l.node < 0 || l.node >= nb)
      throw RunError("nodal load on boundary node " + std::to_string(l.node) + ", valid 0.." +
                         std::to_string(nb - 1),
                     m.label(), m.t_accepted);
    const int nd = m.boundary_nodes[l.node];
    // Loads on clamped dofs go straight into the support.
    for (int c = 0; c < 2; ++c)
      if (m.node_eq[nd][c] >= 0) f[m.node_eq[nd][c]] += l.force[c];
  }
  return f;
}

Vec2 node_value(const PlateSystem::Impl& m, const Vec& x, int nd) {
  Vec2 d = Vec2::Zero();
  for (int c = 0; c < 2; ++c)
    if (m.node_eq[nd][c] >= 0) d[c] = x[m.node_eq[nd][c]];
  return d;
}

}  // namespace

std::string PlateSystem::name() const { return impl_->plate.name; }
std::size_t PlateSystem::n_boundary_nodes() const { return impl_->boundary_nodes.size(); }
const std::vector<coupling::BoundaryEdge>& PlateSystem::boundary_edges() const {
  return impl_->boundary_edges;
}

Vec2 PlateSystem::position_old(int node) const {
  const Impl& m = *impl_;
  const int nd = m.boundary_nodes.at(node);
  return m.node_ref[nd] + node_value(m, m.u, nd);
}

Vec2 PlateSystem::position(int node) const {
  const Impl& m = *impl_;
  const int nd = m.boundary_nodes.at(node);
  return m.node_ref[nd] + node_value(m, m.trial_valid ? m.u_trial : m.u, nd);
}

Vec2 PlateSystem::velocity(int node) const {
  const Impl& m = *impl_;
  const int nd = m.boundary_nodes.at(node);
  return node_value(m, m.trial_valid ? m.v_trial : m.v, nd);
}

Vec2 PlateSystem::undeformed_position(int node) const { return impl_->node_ref.at(impl_->boundary_nodes.at(node)); }

void PlateSystem::solve_step(double t, double dt, const std::vector<coupling::NodalLoad>& loads) {
  Impl& m = *impl_;
  if (loads.empty()) {
    static const Vec none;
    m.newton_step(t, dt, none);
  } else {
    m.newton_step(t, dt, nodal_load_vector(m, loads));
  }
}

coupling::Structure::LoadWeights PlateSystem::load_weights(double dt) const {
  // The same weights the plate gives its own loads (Impl::newton_step).
  const StepCoefficients c = impl_->scheme.coefficients(dt);
  return {c.w_old, c.w_new};
}

void PlateSystem::compliance(const std::vector<coupling::NodalLoad>& loads, std::vector<Vec2>& du) const {
  const Impl& m = *impl_;
  du.assign(m.boundary_nodes.size(), Vec2::Zero());
  if (loads.empty()) return;
  if (!m.eff_valid)
    throw RunError("compliance() needs a solve_step() first (no effective tangent yet)", m.label(),
                   m.t_accepted);
  // d u_{n+1} = du_new_dX K_eff^-1 df: the loads are held over the step, so
  // they enter the residual at the collocation point with weight 1.
  const Vec x = m.eff_solver.solve(nodal_load_vector(m, loads)) * m.eff_coef.du_new_dX;
  for (std::size_t i = 0; i < m.boundary_nodes.size(); ++i) du[i] = node_value(m, x, m.boundary_nodes[i]);
}

void PlateSystem::accept_step() {
  Impl& m = *impl_;
  // Call order (interfaces.h): a step is solved before it is accepted.
  if (!m.trial_valid)
    throw RunError("accept_step() without a solve_step() since the last accept (call order, interfaces.h)",
                   m.label(), m.t_accepted);
  std::swap(m.u, m.u_trial);
  std::swap(m.v, m.v_trial);
  std::swap(m.a, m.a_trial);
  m.u_trial = m.u;
  m.v_trial = m.v;
  m.a_trial = m.a;
  m.t_accepted = m.t_trial;
  ++m.n_steps;
  m.trial_valid = false;
}

}  // namespace seiche::solid
