// Schur complement of the invader block (invader_block.h).
#include "seiche/coupler/invader_block.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

#include "seiche/core/errors.h"

namespace seiche::coupling {

double invader_stiffness(double mass, double dt) { return 2.0 * mass / (dt * dt); }

std::vector<NodalLoad> contact_loads(const std::vector<Contact>& contacts,
                                     const std::vector<double>& lambda) {
  std::map<int, Vec2> by_node;
  for (std::size_t j = 0; j < contacts.size(); ++j) {
    if (lambda[j] == 0.0) continue;
    const Contact& c = contacts[j];
    // The particle is pushed along +n, so the edge is pushed along -n.
    const Vec2 f = -lambda[j] * c.normal;
    auto add = [&](int node, double w) {
      auto [it, inserted] = by_node.try_emplace(node, Vec2::Zero());
      it->second += w * f;
    };
    add(c.node_a, 1.0 - c.eta);
    add(c.node_b, c.eta);
  }
  std::vector<NodalLoad> loads;
  loads.reserve(by_node.size());
  for (const auto& [node, f] : by_node) loads.push_back({node, f});
  return loads;
}

namespace {

// G_s,i . du: the edge part of constraint row i applied to a boundary increment.
double edge_row(const Contact& c, const std::vector<Vec2>& du) {
  return -(1.0 - c.eta) * c.normal.dot(du[c.node_a]) - c.eta * c.normal.dot(du[c.node_b]);
}

void check_finite(const Eigen::VectorXd& v, const Structure& s, const char* what) {
  if (!v.allFinite())
    throw RunError(std::string("non-finite ") + what + " in the invader block",
                   "structure " + s.name(), -1.0);
}

}  // namespace

BlockSolution solve_invader_block(const std::vector<Contact>& contacts,
                                  const std::vector<double>& masses, double dt,
                                  const Structure& structure, const std::vector<NodalLoad>& f0,
                                  const BlockOptions& options) {
  const int n = static_cast<int>(contacts.size());
  BlockSolution sol;
  sol.lambda.assign(n, 0.0);
  sol.particle_dx.assign(n, Vec2::Zero());
  if (n == 0) return sol;
  const std::size_t n_nodes = structure.n_boundary_nodes();

  // A = D + G_s C G_s^T, one compliance solve per contact (column j is the
  // structure's response to a unit multiplier of contact j).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b(n);
  std::vector<Vec2> du;
  for (int j = 0; j < n; ++j) {
    const Contact& cj = contacts[j];
    const double k = invader_stiffness(masses[cj.particle], dt);
    SEICHE_CHECK(k > 0.0, "particle mass must be positive");
    A(j, j) += 1.0 / k;
    b(j) = cj.depth;
    std::vector<NodalLoad> unit = contact_loads({cj}, {1.0});
    du.assign(n_nodes, Vec2::Zero());
    structure.compliance(unit, du);
    SEICHE_CHECK(du.size() == n_nodes, "compliance() must return one increment per boundary node");
    for (int i = 0; i < n; ++i) A(i, j) += edge_row(contacts[i], du);
  }
  if (!f0.empty()) {
    du.assign(n_nodes, Vec2::Zero());
    structure.compliance(f0, du);
    for (int i = 0; i < n; ++i) b(i) += edge_row(contacts[i], du);
  }
  // The compliance is symmetric in exact arithmetic; symmetrise the rounding.
  A = 0.5 * (A + A.transpose()).eval();
  check_finite(b, structure, "right-hand side");

  const double r_tol = 1e-12 * std::max(b.cwiseAbs().maxCoeff(), 1e-300);
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(n);
  // A rigid structure (zero compliance) leaves A diagonal: the contacts do
  // not interact and each is active exactly when it penetrates.
  if ((A - Eigen::MatrixXd(A.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0.0) {
    sol.active_set_iterations = 1;
    for (int j = 0; j < n; ++j) {
      sol.lambda[j] = std::max(0.0, b(j)) / A(j, j);
      if (sol.lambda[j] > 0.0) ++sol.n_active;
      sol.particle_dx[j] = sol.lambda[j] / invader_stiffness(masses[contacts[j].particle], dt) * contacts[j].normal;
    }
    sol.loads = contact_loads(contacts, sol.lambda);
    return sol;
  }
  std::vector<char> active(n), next(n);
  for (int i = 0; i < n; ++i) active[i] = b(i) > 0.0;
  bool converged = false;
  for (int it = 0; it < options.max_active_set_iterations; ++it) {
    ++sol.active_set_iterations;
    std::vector<int> idx;
    for (int i = 0; i < n; ++i)
      if (active[i]) idx.push_back(i);
    lambda.setZero();
    if (!idx.empty()) {
      const int m = static_cast<int>(idx.size());
      Eigen::MatrixXd Aa(m, m);
      Eigen::VectorXd ba(m);
      for (int p = 0; p < m; ++p) {
        ba(p) = b(idx[p]);
        for (int q = 0; q < m; ++q) Aa(p, q) = A(idx[p], idx[q]);
      }
      Eigen::LDLT<Eigen::MatrixXd> ldlt(Aa);
      const Eigen::VectorXd la = ldlt.solve(ba);
      check_finite(la, structure, "contact multiplier");
      for (int p = 0; p < m; ++p) lambda(idx[p]) = la(p);
    }
    const Eigen::VectorXd r = b - A * lambda;  // remaining penetration
    for (int i = 0; i < n; ++i) next[i] = active[i] ? (lambda(i) > 0.0) : (r(i) > r_tol);
    if (next == active) {
      converged = true;
      break;
    }
    active = next;
  }
  if (!converged) {
    // The set cycles (rare, near-degenerate contacts): projected Gauss-Seidel
    // on the same SPD matrix converges from any start.
    sol.used_fallback = true;
    lambda = lambda.cwiseMax(0.0);
    for (int sweep = 0; sweep < 10000; ++sweep) {
      double change = 0.0;
      for (int i = 0; i < n; ++i) {
        const double li = std::max(0.0, lambda(i) + (b(i) - A.row(i).dot(lambda)) / A(i, i));
        change = std::max(change, std::abs(li - lambda(i)) * A(i, i));
        lambda(i) = li;
      }
      if (change <= r_tol) break;
    }
  }
  const Eigen::VectorXd r = b - A * lambda;
  sol.max_residual_depth = std::max(0.0, r.maxCoeff());
  for (int j = 0; j < n; ++j) {
    sol.lambda[j] = std::max(0.0, lambda(j));
    if (sol.lambda[j] > 0.0) ++sol.n_active;
    const Contact& c = contacts[j];
    sol.particle_dx[j] = sol.lambda[j] / invader_stiffness(masses[c.particle], dt) * c.normal;
  }
  sol.loads = contact_loads(contacts, sol.lambda);
  return sol;
}

}  // namespace seiche::coupling
