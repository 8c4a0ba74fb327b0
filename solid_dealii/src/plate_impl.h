// Private to solid_dealii: the plate's data behind PlateSystem's pimpl.
// No deal.II types appear here either, so the adapter and the dry model
// compile without deal.II; everything deal.II builds (mesh, DoFHandler, FE,
// quadrature, constraints) is turned into flat arrays once in plate.cc.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "seiche/solid/solid.h"

namespace seiche::solid {

using SpMat = Eigen::SparseMatrix<double>;
using Vec = Eigen::VectorXd;

struct PlateSystem::Impl {
  // --- parameters ---
  SolidParams solid;
  PlateParams plate;
  int index = 0;
  SceneCommon common;
  StepScheme scheme{IntegratorParams{}};
  double lambda = 0.0, mu = 0.0;  // Lame constants used in 2D (plane stress: reduced lambda)
  double lambda_3d = 0.0;         // for the out-of-plane stress in plane strain
  double a0 = 0.0, a1 = 0.0;      // Rayleigh coefficients

  // --- mesh data, flattened (built in plate.cc with deal.II) ---
  int n_cells = 0, n_cell_nodes = 0, n_cell_dofs = 0, n_qp = 0;
  int n_nodes = 0, n_eq = 0;
  std::vector<Vec2> node_ref;           // reference position of every node
  std::vector<std::array<int, 2>> node_eq;  // free-dof index of (x, y), -1 if clamped
  std::vector<int> cell_node;           // n_cells * n_cell_nodes
  std::vector<int> cell_eq;             // n_cells * n_cell_dofs (local dof k = 2 a + comp)
  std::vector<double> qp_jxw;           // n_cells * n_qp
  std::vector<double> qp_n;             // n_cells * n_qp * n_cell_nodes
  std::vector<double> qp_dn;            // n_cells * n_qp * n_cell_nodes * 2 (reference gradients)
  std::vector<Vec2> cell_center;        // reference centre, for messages
  std::vector<std::array<int, 4>> cell_vertices;  // corner nodes, counter-clockwise
  std::vector<int> vertex_nodes;        // distinct corner nodes (snapshot points)
  std::vector<int> node_to_vertex;      // node -> snapshot point index or -1
  std::vector<int> cell_pos;            // n_cells * n_cell_dofs^2: index into matrix values or -1

  // --- matrices on one fixed pattern ---
  SpMat M, K0, K_eff;  // K0: tangent of the initial state (Rayleigh damping)
  mutable SpMat KT;  // tangent at the last assembled state
  Eigen::SimplicialLDLT<SpMat> eff_solver;   // effective (dynamic) tangent
  Eigen::SimplicialLDLT<SpMat> mass_solver;  // for the initial acceleration
  bool eff_analyzed = false;
  bool eff_valid = false;
  StepCoefficients eff_coef;                 // coefficients of the factorised K_eff
  double eff_dt = 0.0;
  int n_factorizations = 0;

  // --- load vectors (free dofs) ---
  Vec f_body_x, f_body_y;  // per unit body force along x, y (N/m per m/s^2)
  Vec f_traction;          // dead edge tractions
  Vec f_tip_x, f_tip_y;    // per unit N/m of free-edge load
  Vec2 tip_load{0, 0};
  double total_mass = 0.0;

  // --- coupler boundary ---
  std::vector<int> boundary_nodes;  // node ids, counter-clockwise
  std::vector<coupling::BoundaryEdge> boundary_edges;

  // --- tip: nodes and weights giving the middle of the tip edge ---
  std::vector<std::pair<int, double>> tip;
  Vec2 tip_ref{0, 0};

  // --- monitors (plate.monitors): the cell holding each point, and there
  // every cell node's shape value and real-coordinate gradient (x, y) ---
  struct MonitorPoint {
    int cell = -1;
    std::vector<double> n, dn;
  };
  std::vector<MonitorPoint> monitor_points;

  // --- state (free dofs) ---
  Vec u, v, a;                  // accepted at t_accepted
  Vec u_trial, v_trial, a_trial;
  double t_accepted = 0.0;
  double t_trial = 0.0;
  bool trial_valid = false;
  int last_iterations = 0;
  double last_rel_residual = 0.0;
  long n_steps = 0;
  double tip_equilibrium_x = 0.0;  // m, tip x of the initial equilibrium (before a release load)
  double first_period = 0.0;    // s, of the initial state (for stable_dt)
  std::vector<double> initial_frequencies;

  // --- scratch ---
  Vec us, vs, as, r, X, dX, f_int_work, tmp;

  // plate_mesh.cc (the only deal.II code)
  void build_mesh();
  // plate.cc
  void material_response(const double F[2][2], double S[3], double D[3][3], double* psi,
                         double* s33) const;
  void deformation_gradient(int c, int q, const double* ue, double F[2][2]) const;
  /// Cauchy stress sigma = F S F^T / J at a point of deformation gradient F:
  /// {xx, yy, xy, zz} (zz the out-of-plane stress of plane strain, 0 in plane stress).
  std::array<double, 4> cauchy_stress(const double F[2][2]) const;
  /// The cell's displacement (free dofs of `disp`, 0 where clamped), per local dof.
  void cell_displacement(int c, const Vec& disp, double* ue) const;
  /// Internal force (and tangent values into KT if `tangent`), strain energy if asked.
  void assemble(const Vec& disp, Vec* f_int, bool tangent, double time, double* energy) const;
  Vec external_force(double time) const;
  /// While true, external_force() sees the table at rest (gravity only): the
  /// static start is the equilibrium before the excitation begins, even for a
  /// pulse whose acceleration jumps at t = 0 (B, Cn).
  bool table_at_rest = false;
  void factorize_effective(const StepCoefficients& c, double dt);
  void newton_step(double t, double dt, const Vec& f_extra);
  void static_solve(double t, const Vec2& extra_tip, int n_increments);
  bool is_stable(const SpMat& K) const;
  std::vector<double> frequencies(int n_modes) const;
  void initial_acceleration();
  Vec2 tip_of(const Vec& disp) const;
  std::string label() const;  // "plate 'name'"
};

}  // namespace seiche::solid
