// The monolithic invader block of one structure (paper Eq. 14), solved by a
// Schur complement through the structure's compliance.
//
// Unknowns of one step: the displacement corrections dx_i of the invaders,
// the structure's boundary increment du, and one normal contact multiplier
// lambda_i per invader (N/m; > 0 is compressive). With
//   k_i = 2 m_i / dt^2          effective stiffness of invader i: a force f held
//                               over a leap-frog step moves the particle by
//                               dt^2 f / (2 m) (the paper's M_inv * 2/dt^2),
//   G_i = [ n_i^T | -(1-eta_i) n_i^T at node F | -eta_i n_i^T at node S ],
//   g_i = penetration depth at the trial state (m, > 0 inside),
//   C   = K_eff^-1 on boundary nodes (Structure::compliance),
//   f0  = the nodal loads the structure's trial state was solved with,
// stationarity of  1/2 k |dx|^2 + 1/2 du^T K du - lambda^T (G_p dx + G_s du - g)
// (with the structure's own residual zero at its trial state) gives
//   dx_i = lambda_i n_i / k_i,   nodal loads f = G_s^T lambda,   du = C (f - f0),
// and the multipliers solve the Schur complement
//   (D + G_s C G_s^T) lambda = g + G_s C f0,     D = diag(1 / k_i),
// subject to lambda >= 0 and no remaining penetration (a linear
// complementarity problem with a symmetric positive definite matrix). The
// active set starts with the contacts of positive depth; a contact whose
// multiplier comes out tensile is released, an inactive one that still
// penetrates is added, and the block is solved again, at most
// max_active_set_iterations times; if the set still changes, projected
// Gauss-Seidel on the same matrix finishes the solve.
#pragma once

#include <vector>

#include "seiche/coupler/detection.h"
#include "seiche/coupler/interfaces.h"

namespace seiche::coupling {

struct BlockOptions {
  int max_active_set_iterations = 20;
};

struct BlockSolution {
  std::vector<double> lambda;       ///< per contact (N/m), >= 0; 0 for released contacts
  std::vector<Vec2> particle_dx;    ///< per contact: lambda n / k (m)
  std::vector<NodalLoad> loads;     ///< G_s^T lambda, one entry per loaded boundary node (N/m)
  int active_set_iterations = 0;    ///< solves of the reduced block
  bool used_fallback = false;       ///< projected Gauss-Seidel was needed
  int n_active = 0;                 ///< contacts with lambda > 0
  double max_residual_depth = 0.0;  ///< largest g - (A lambda) left, linearised (m)
};

/// Effective stiffness of an invader in the leap-frog step (N/m per m): 2 m / dt^2.
double invader_stiffness(double mass, double dt);

/// Solves the block for the contacts of one structure. `masses` are all
/// particle masses (kg/m) indexed by Contact::particle; `f0` the loads of the
/// structure's last solve_step. Calls structure.compliance() once per contact
/// (plus once for f0 when it is not empty). Throws RunError on a non-finite result.
BlockSolution solve_invader_block(const std::vector<Contact>& contacts,
                                  const std::vector<double>& masses, double dt,
                                  const Structure& structure, const std::vector<NodalLoad>& f0,
                                  const BlockOptions& options = {});

/// Nodal loads G_s^T lambda of contacts (weights 1 - eta and eta, direction -n),
/// summed per node, in ascending node order.
std::vector<NodalLoad> contact_loads(const std::vector<Contact>& contacts,
                                     const std::vector<double>& lambda);

}  // namespace seiche::coupling
