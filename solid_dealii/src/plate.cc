// The plate's mechanics on the flat arrays built by plate_mesh.cc: material
// law, assembly, Newton in every time step, static equilibrium, natural
// frequencies, diagnostics. No deal.II include here (it only owns the mesh).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>

#include "seiche/core/analysis.h"
#include "plate_impl.h"
#include "seiche/core/errors.h"
#include "seiche/core/format.h"

namespace seiche::solid {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Voigt pairs (11, 22, 12) of the 2D tensors.
constexpr int kVi[3] = {0, 1, 0};
constexpr int kVj[3] = {0, 1, 1};

}  // namespace

std::string PlateSystem::Impl::label() const { return "plate '" + plate.name + "'"; }

// St. Venant-Kirchhoff: S = lambda tr(E) I + 2 mu E, constant D (paper sec. 2.1).
// Compressible neo-Hookean: psi = mu/2 (I1 - 3) - mu ln J + lambda/2 (ln J)^2,
// S = mu (I - C^-1) + lambda ln J C^-1 (plane strain: C33 = 1).
// S and D are in Voigt form with engineering shear (S12, D entries on 2 E12).
void PlateSystem::Impl::material_response(const double F[2][2], double S[3], double D[3][3],
                                          double* psi, double* s33) const {
  const double C[2][2] = {{F[0][0] * F[0][0] + F[1][0] * F[1][0], F[0][0] * F[0][1] + F[1][0] * F[1][1]},
                          {F[0][0] * F[0][1] + F[1][0] * F[1][1], F[0][1] * F[0][1] + F[1][1] * F[1][1]}};
  if (solid.material.model == MaterialModel::saint_venant_kirchhoff) {
    const double E11 = 0.5 * (C[0][0] - 1.0), E22 = 0.5 * (C[1][1] - 1.0), E12 = 0.5 * C[0][1];
    const double tr = E11 + E22;
    S[0] = lambda * tr + 2.0 * mu * E11;
    S[1] = lambda * tr + 2.0 * mu * E22;
    S[2] = 2.0 * mu * E12;
    if (D) {
      D[0][0] = D[1][1] = lambda + 2.0 * mu;
      D[0][1] = D[1][0] = lambda;
      D[2][2] = mu;
      D[0][2] = D[2][0] = D[1][2] = D[2][1] = 0.0;
    }
    if (psi) *psi = 0.5 * lambda * tr * tr + mu * (E11 * E11 + E22 * E22 + 2.0 * E12 * E12);
    if (s33) *s33 = solid.plane == PlaneMode::strain ? lambda * tr : 0.0;
    return;
  }
  const double J = F[0][0] * F[1][1] - F[0][1] * F[1][0];
  const double lnJ = std::log(J);
  const double detC = J * J;
  const double Ci[2][2] = {{C[1][1] / detC, -C[0][1] / detC}, {-C[1][0] / detC, C[0][0] / detC}};
  for (int p = 0; p < 3; ++p) {
    const int I = kVi[p], Jj = kVj[p];
    S[p] = mu * ((I == Jj ? 1.0 : 0.0) - Ci[I][Jj]) + lambda * lnJ * Ci[I][Jj];
  }
  if (D) {
    const double m = mu - lambda * lnJ;
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) {
        const int I = kVi[p], Jj = kVj[p], K = kVi[q], L = kVj[q];
        D[p][q] = lambda * Ci[I][Jj] * Ci[K][L] + m * (Ci[I][K] * Ci[Jj][L] + Ci[I][L] * Ci[Jj][K]);
      }
  }
  if (psi) *psi = 0.5 * mu * (C[0][0] + C[1][1] - 2.0) - mu * lnJ + 0.5 * lambda * lnJ * lnJ;
  if (s33) *s33 = lambda * lnJ;
}

// F = I + sum_a u_a (x) grad_X N_a at Gauss point q of cell c.
namespace {
// F = I + sum_a u_a (x) grad N_a, from the nn nodes' gradients dn (x, y per node).
void gradient_from(const double* dn, int nn, const double* ue, double F[2][2]) {
  F[0][0] = F[1][1] = 1.0;
  F[0][1] = F[1][0] = 0.0;
  for (int a = 0; a < nn; ++a)
    for (int i = 0; i < 2; ++i) {
      F[i][0] += ue[2 * a + i] * dn[2 * a];
      F[i][1] += ue[2 * a + i] * dn[2 * a + 1];
    }
}

double von_mises(const std::array<double, 4>& s) {
  return std::sqrt(0.5 * ((s[0] - s[1]) * (s[0] - s[1]) + (s[1] - s[3]) * (s[1] - s[3]) +
                          (s[3] - s[0]) * (s[3] - s[0])) +
                   3.0 * s[2] * s[2]);
}
}  // namespace

void PlateSystem::Impl::deformation_gradient(int c, int q, const double* ue, double F[2][2]) const {
  gradient_from(&qp_dn[2 * (c * n_qp + q) * n_cell_nodes], n_cell_nodes, ue, F);
}

void PlateSystem::Impl::cell_displacement(int c, const Vec& disp, double* ue) const {
  for (int k = 0; k < n_cell_dofs; ++k) ue[k] = cell_eq[c * n_cell_dofs + k] >= 0 ? disp[cell_eq[c * n_cell_dofs + k]] : 0.0;
}

std::array<double, 4> PlateSystem::Impl::cauchy_stress(const double F[2][2]) const {
  const double J = F[0][0] * F[1][1] - F[0][1] * F[1][0];
  double S[3], s33 = 0.0;
  material_response(F, S, nullptr, nullptr, &s33);
  const double Sm[2][2] = {{S[0], S[2]}, {S[2], S[1]}};
  double FS[2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) FS[i][j] = F[i][0] * Sm[0][j] + F[i][1] * Sm[1][j];
  auto sij = [&](int i, int j) { return (FS[i][0] * F[j][0] + FS[i][1] * F[j][1]) / J; };
  return {sij(0, 0), sij(1, 1), sij(0, 1), s33 / J};
}

// f_int,a = int B_a^T S dV and K_ab = int (B_a^T D B_b + (grad N_a . S grad N_b) I) dV,
// with B_a the Green-Lagrange variation for node a (total-Lagrangian, Bathe sec. 6.2).
void PlateSystem::Impl::assemble(const Vec& disp, Vec* f_int, bool tangent, double time,
                                 double* energy) const {
  if (f_int) f_int->setZero(n_eq);
  if (tangent) {
    if (KT.nonZeros() != M.nonZeros()) KT = M;
    std::fill(KT.valuePtr(), KT.valuePtr() + KT.nonZeros(), 0.0);
  }
  if (energy) *energy = 0.0;
  const int nd = n_cell_dofs, nn = n_cell_nodes;
  double ue[18], fe[18], Ke[18 * 18], B[9][3][2], DB[3][2];
  for (int c = 0; c < n_cells; ++c) {
    const int* eq = &cell_eq[c * nd];
    cell_displacement(c, disp, ue);
    if (f_int) std::fill(fe, fe + nd, 0.0);
    if (tangent) std::fill(Ke, Ke + nd * nd, 0.0);
    for (int q = 0; q < n_qp; ++q) {
      const double* dn = &qp_dn[2 * (c * n_qp + q) * nn];
      const double jxw = qp_jxw[c * n_qp + q];
      double F[2][2];
      deformation_gradient(c, q, ue, F);
      const double J = F[0][0] * F[1][1] - F[0][1] * F[1][0];
      // Always on (release builds too): an inverted element has no meaning.
      if (!(J > 0.0))
        throw RunError("inverted element: det F = " + fmt(J) + " <= 0 in cell " + std::to_string(c) +
                           " (reference centre (" + fmt(cell_center[c].x(), 5) + ", " +
                           fmt(cell_center[c].y(), 5) + ") m)",
                       label(), time);
      double S[3], D[3][3], psi = 0.0;
      material_response(F, S, tangent ? D : nullptr, energy ? &psi : nullptr, nullptr);
      if (energy) *energy += psi * jxw;
      if (!f_int && !tangent) continue;
      for (int a = 0; a < nn; ++a) {
        const double d0 = dn[2 * a], d1 = dn[2 * a + 1];
        for (int i = 0; i < 2; ++i) {
          B[a][0][i] = F[i][0] * d0;
          B[a][1][i] = F[i][1] * d1;
          B[a][2][i] = F[i][0] * d1 + F[i][1] * d0;
        }
        if (f_int)
          for (int i = 0; i < 2; ++i)
            fe[2 * a + i] += (B[a][0][i] * S[0] + B[a][1][i] * S[1] + B[a][2][i] * S[2]) * jxw;
      }
      if (!tangent) continue;
      for (int b = 0; b < nn; ++b) {
        for (int p = 0; p < 3; ++p)
          for (int k = 0; k < 2; ++k)
            DB[p][k] = D[p][0] * B[b][0][k] + D[p][1] * B[b][1][k] + D[p][2] * B[b][2][k];
        const double sb0 = S[0] * dn[2 * b] + S[2] * dn[2 * b + 1];
        const double sb1 = S[2] * dn[2 * b] + S[1] * dn[2 * b + 1];
        for (int a = 0; a < nn; ++a) {
          const double g = (dn[2 * a] * sb0 + dn[2 * a + 1] * sb1) * jxw;
          for (int i = 0; i < 2; ++i)
            for (int k = 0; k < 2; ++k) {
              double m = B[a][0][i] * DB[0][k] + B[a][1][i] * DB[1][k] + B[a][2][i] * DB[2][k];
              Ke[(2 * a + i) * nd + 2 * b + k] += m * jxw + (i == k ? g : 0.0);
            }
        }
      }
    }
    if (f_int)
      for (int k = 0; k < nd; ++k)
        if (eq[k] >= 0) (*f_int)[eq[k]] += fe[k];
    if (tangent) {
      const int* pos = &cell_pos[static_cast<size_t>(c) * nd * nd];
      double* val = KT.valuePtr();
      for (int k = 0; k < nd * nd; ++k)
        if (pos[k] >= 0) val[pos[k]] += Ke[k];
    }
  }
}

Vec PlateSystem::Impl::external_force(double time) const {
  const Vec2 b = table_at_rest ? common.body_force.gravity : common.body_force(time);
  Vec f = b.x() * f_body_x + b.y() * f_body_y + f_traction;
  if (tip_load.x() != 0.0) f += tip_load.x() * f_tip_x;
  if (tip_load.y() != 0.0) f += tip_load.y() * f_tip_y;
  return f;
}

void PlateSystem::Impl::factorize_effective(const StepCoefficients& c, double dt) {
  if (K_eff.nonZeros() != M.nonZeros()) K_eff = M;
  const double cm = c.c_a + c.c_v * a0, ck0 = c.c_v * a1, ckt = c.c_u;
  const double* m = M.valuePtr();
  const double* k0 = K0.valuePtr();
  const double* kt = KT.valuePtr();
  double* ke = K_eff.valuePtr();
  for (int i = 0; i < M.nonZeros(); ++i) ke[i] = cm * m[i] + ck0 * k0[i] + ckt * kt[i];
  if (!eff_analyzed) {
    eff_solver.analyzePattern(K_eff);
    eff_analyzed = true;
  }
  eff_solver.factorize(K_eff);
  if (eff_solver.info() != Eigen::Success)
    throw RunError("the effective tangent could not be factorised", label(), t_accepted + dt);
  eff_coef = c;
  eff_dt = dt;
  eff_valid = true;
  ++n_factorizations;
}

void PlateSystem::Impl::newton_step(double t, double dt, const Vec& f_extra) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw RunError("time step must be positive and finite, got " + fmt(dt), label(), t);
  const StepCoefficients coef = scheme.coefficients(dt);
  const double t_eval = t + coef.w_new * dt;
  Vec f_star = coef.w_old * external_force(t) + coef.w_new * external_force(t + dt);
  if (f_extra.size() == n_eq) f_star += f_extra;
  const NewtonParams& np = solid.newton;
  scheme.predict(u, X);
  std::vector<double> history;
  double scale = 0.0, prev = 0.0;
  bool full_newton = !np.reuse_factorization;
  bool converged = false;
  int solves = 0;
  for (int it = 0; it <= np.max_iterations; ++it) {
    scheme.collocation_state(dt, u, v, a, X, us, vs, as);
    assemble(us, &f_int_work, false, t_eval, nullptr);
    tmp = as + a0 * vs;
    r.noalias() = M * tmp;
    if (a1 != 0.0) r.noalias() += a1 * (K0 * vs);
    r += f_int_work - f_star;
    const double rn = r.norm();
    if (!std::isfinite(rn))
      throw RunError("Newton residual is not finite (NaN or inf) at iteration " + std::to_string(it),
                     label() + ", step " + std::to_string(n_steps + 1), t_eval);
    if (it == 0) scale = std::max({rn, f_star.norm(), 1e-300});
    history.push_back(rn / scale);
    if (rn <= np.residual_tolerance * scale) {
      converged = true;
      break;
    }
    if (it == np.max_iterations) break;
    // Modified Newton: keep the factorisation while the residual drops fast;
    // refactorise at the current state when it does not, or after half the
    // allowed iterations switch to full Newton.
    const bool slow = it > 0 && rn > 0.25 * prev;
    if (it >= np.max_iterations / 2) full_newton = true;
    if (full_newton || slow || !eff_valid || eff_dt != dt) {
      assemble(us, nullptr, true, t_eval, nullptr);
      factorize_effective(coef, dt);
    }
    dX = eff_solver.solve(r);
    X -= dX;
    ++solves;
    prev = rn;
    if (dX.norm() <= np.update_tolerance * plate.height) {
      converged = true;
      break;
    }
  }
  if (!converged) {
    std::ostringstream os;
    os << "Newton did not converge in " << np.max_iterations << " iterations; relative residuals:";
    for (double h : history) os << " " << std::setprecision(3) << h;
    os << " (tolerance " << np.residual_tolerance << ")";
    throw RunError(os.str(), label() + ", step " + std::to_string(n_steps + 1), t + dt);
  }
  last_iterations = solves;
  last_rel_residual = history.back();
  if (!eff_valid || eff_dt != dt) {
    // Keep compliance() consistent with this step's time-discrete tangent.
    assemble(us, nullptr, true, t_eval, nullptr);
    factorize_effective(coef, dt);
  }
  t_trial = t + dt;
  scheme.finish(dt, u, v, a, X, u_trial, v_trial, a_trial);
  if (!u_trial.allFinite() || !v_trial.allFinite())
    throw RunError("the new state is not finite", label() + ", step " + std::to_string(n_steps + 1),
                   t + dt);
  trial_valid = true;
}

bool PlateSystem::Impl::is_stable(const SpMat& K) const {
  Eigen::SimplicialLDLT<SpMat> ldlt(K);
  if (ldlt.info() != Eigen::Success) return false;
  return ldlt.vectorD().minCoeff() > 0.0;
}

void PlateSystem::Impl::static_solve(double t, const Vec2& extra_tip, int n_increments) {
  Vec f_target = external_force(t) + extra_tip.x() * f_tip_x + extra_tip.y() * f_tip_y;
  Vec U = u;
  Vec f_start;
  assemble(U, &f_start, false, t, nullptr);  // U is in equilibrium with f_start
  const NewtonParams& np = solid.newton;
  Eigen::SimplicialLDLT<SpMat> ldlt;
  bool analyzed = false;
  double lam = 0.0, dlam = 1.0 / std::max(1, n_increments);
  int n_cuts = 0;
  std::string last_problem;
  while (lam < 1.0) {
    const double lam_try = std::min(1.0, lam + dlam);
    const Vec f = f_start + lam_try * (f_target - f_start);
    const double scale = std::max({f.norm(), f_start.norm(), 1e-300});
    Vec W = U;
    bool ok = false;
    int its = 0;
    try {
      for (its = 0; its < 4 * np.max_iterations; ++its) {
        assemble(W, &f_int_work, true, t, nullptr);
        r = f_int_work - f;
        const double rn = r.norm();
        if (!std::isfinite(rn)) {
          last_problem = "residual not finite";
          break;
        }
        if (rn <= np.residual_tolerance * scale) {
          ok = true;
          break;
        }
        if (!analyzed) {
          ldlt.analyzePattern(KT);
          analyzed = true;
        }
        ldlt.factorize(KT);
        if (ldlt.info() != Eigen::Success) {
          last_problem = "singular tangent";
          break;
        }
        dX = ldlt.solve(r);
        W -= dX;
        if (dX.norm() <= np.update_tolerance * plate.height) {
          ok = true;
          break;
        }
      }
      if (!ok && last_problem.empty()) last_problem = "no convergence";
    } catch (const RunError& e) {
      last_problem = e.what();
      ok = false;
    }
    if (ok) {
      U = W;
      lam = lam_try;
      if (its < 6) dlam = std::min(2.0 * dlam, 1.0);
    } else {
      dlam *= 0.5;
      if (++n_cuts > 14)
        throw RunError("static equilibrium not found: stopped at load fraction " + fmt(lam, 4) +
                           " after " + std::to_string(n_cuts) + " load-step cuts (last: " +
                           last_problem + ")",
                       label(), t);
    }
  }
  u = U;
  v = Vec::Zero(n_eq);
  a = Vec::Zero(n_eq);
  assemble(u, nullptr, true, t, nullptr);
  if (!is_stable(KT)) {
    // The straight equilibrium exists but is unstable: with a symmetric
    // plate and load, Newton lands on it and the tangent is indefinite.
    const double l_cr = self_buckling_height(solid, plate, common.body_force(t).norm());
    throw RunError("static equilibrium is unstable (the tangent stiffness is not positive "
                   "definite): the plate buckles under its loads; for self-weight alone the "
                   "critical height 1.986 (EI/q)^(1/3) is " + fmt(l_cr, 4) + " m, the plate is " +
                       fmt(plate.height, 4) + " m",
                   label(), t);
  }
  u_trial = u;
  v_trial = v;
  a_trial = a;
  trial_valid = false;
  eff_valid = false;
}

std::vector<double> PlateSystem::Impl::frequencies(int n_modes) const {
  assemble(u, nullptr, true, t_accepted, nullptr);
  Eigen::SimplicialLDLT<SpMat> ldlt(KT);
  if (ldlt.info() != Eigen::Success || ldlt.vectorD().minCoeff() <= 0.0)
    throw RunError("natural frequencies: the tangent stiffness is not positive definite (the "
                   "plate is unstable in its current state)",
                   label(), t_accepted);
  const int n = std::min(n_modes, n_eq);
  const int p = std::min(n_eq, std::max(2 * n, n + 8));
  Eigen::MatrixXd Xs(n_eq, p);
  unsigned long seed = 12345;
  for (int j = 0; j < p; ++j)
    for (int i = 0; i < n_eq; ++i) {
      seed = seed * 6364136223846793005UL + 1442695040888963407UL;
      Xs(i, j) = static_cast<double>((seed >> 33) % 2000) / 1000.0 - 1.0;
    }
  Eigen::VectorXd lam_old = Eigen::VectorXd::Constant(n, -1.0), lam(n);
  for (int it = 0; it < 300; ++it) {
    Eigen::MatrixXd Y = ldlt.solve(M * Xs);
    Eigen::MatrixXd Kr = Y.transpose() * (KT * Y);
    Eigen::MatrixXd Mr = Y.transpose() * (M * Y);
    Kr = 0.5 * (Kr + Kr.transpose()).eval();
    Mr = 0.5 * (Mr + Mr.transpose()).eval();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kr, Mr);
    Xs = Y * es.eigenvectors();
    lam = es.eigenvalues().head(n);
    if (((lam - lam_old).array().abs() <= 1e-12 * lam.array().abs()).all()) break;
    lam_old = lam;
  }
  std::vector<double> f(n);
  for (int i = 0; i < n; ++i) f[i] = std::sqrt(std::max(0.0, lam[i])) / (2.0 * kPi);
  return f;
}

void PlateSystem::Impl::initial_acceleration() {
  Vec rhs = external_force(t_accepted);
  assemble(u, &f_int_work, false, t_accepted, nullptr);
  rhs -= f_int_work + a0 * (M * v);
  if (a1 != 0.0) rhs -= a1 * (K0 * v);
  a = mass_solver.solve(rhs);
  a_trial = a;
}

Vec2 PlateSystem::Impl::tip_of(const Vec& disp) const {
  Vec2 d = Vec2::Zero();
  for (const auto& [nd, w] : tip)
    for (int c = 0; c < 2; ++c)
      if (node_eq[nd][c] >= 0) d[c] += w * disp[node_eq[nd][c]];
  return d;
}

// ---------------------------------------------------------------------------

PlateSystem::PlateSystem(const SolidParams& solid, int index, const SceneCommon& common)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  SEICHE_CHECK(index >= 0 && index < static_cast<int>(solid.plates.size()), "plate index out of range");
  m.solid = solid;
  m.plate = solid.plates[index];
  m.index = index;
  m.common = common;
  m.scheme = StepScheme(solid.integrator);
  const double E = solid.material.youngs_modulus, nu = solid.material.poisson_ratio;
  m.mu = E / (2.0 * (1.0 + nu));
  m.lambda_3d = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  // Plane stress: the 2D law with lambda* = 2 mu lambda / (lambda + 2 mu)
  // (exact for small strains, the usual choice for St. Venant-Kirchhoff).
  m.lambda = solid.plane == PlaneMode::strain ? m.lambda_3d
                                              : 2.0 * m.mu * m.lambda_3d / (m.lambda_3d + 2.0 * m.mu);
  m.build_mesh();

  // Consistent mass and the unit body-force vectors.
  const double rho = solid.material.density;
  m.f_body_x = Vec::Zero(m.n_eq);
  m.f_body_y = Vec::Zero(m.n_eq);
  m.total_mass = 0.0;
  const int nn = m.n_cell_nodes, nd = m.n_cell_dofs;
  double* mv = m.M.valuePtr();
  for (int c = 0; c < m.n_cells; ++c) {
    const int* pos = &m.cell_pos[static_cast<size_t>(c) * nd * nd];
    for (int q = 0; q < m.n_qp; ++q) {
      const double jxw = m.qp_jxw[c * m.n_qp + q];
      const double* N = &m.qp_n[(c * m.n_qp + q) * nn];
      m.total_mass += rho * jxw;
      for (int a = 0; a < nn; ++a) {
        const int ex = m.cell_eq[c * nd + 2 * a], ey = m.cell_eq[c * nd + 2 * a + 1];
        if (ex >= 0) m.f_body_x[ex] += rho * N[a] * jxw;
        if (ey >= 0) m.f_body_y[ey] += rho * N[a] * jxw;
        for (int b = 0; b < nn; ++b)
          for (int i = 0; i < 2; ++i) {
            const int k = (2 * a + i) * nd + 2 * b + i;
            if (pos[k] >= 0) mv[pos[k]] += rho * N[a] * N[b] * jxw;
          }
      }
    }
  }
  m.mass_solver.compute(m.M);
  SEICHE_CHECK(m.mass_solver.info() == Eigen::Success, "mass matrix factorisation failed");
  m.u = Vec::Zero(m.n_eq);
  m.assemble(m.u, nullptr, true, 0.0, nullptr);
  m.K0 = m.KT;
  m.tip_load = m.plate.tip_load;
  m.v = m.a = m.u_trial = m.v_trial = m.a_trial = m.u;
}

PlateSystem::~PlateSystem() = default;

void PlateSystem::initialize() {
  Impl& m = *impl_;
  m.u.setZero(m.n_eq);
  m.v.setZero(m.n_eq);
  m.a.setZero(m.n_eq);
  m.t_accepted = 0.0;
  m.n_steps = 0;
  m.eff_valid = false;
  m.table_at_rest = true;  // the static start: before the table moves
  if (m.plate.static_start) m.static_solve(0.0, Vec2::Zero(), 1);
  m.tip_equilibrium_x = m.tip_of(m.u).x();
  // The stiffness-proportional damping uses the tangent of this initial
  // (prestressed) state, so the ratio fitted at its natural frequencies is
  // what that state's modes get.
  m.assemble(m.u, nullptr, true, 0.0, nullptr);
  m.K0 = m.KT;
  m.initial_frequencies = m.frequencies(3);
  m.first_period = 1.0 / m.initial_frequencies[0];

  const DampingParams& d = m.solid.damping;
  const double two_pi = 2.0 * kPi;
  switch (d.kind) {
    case DampingParams::Kind::none: m.a0 = m.a1 = 0.0; break;
    case DampingParams::Kind::coefficients: m.a0 = d.alpha; m.a1 = d.beta; break;
    case DampingParams::Kind::ratio_mass_only:
    case DampingParams::Kind::ratio_stiffness_only: {
      const double w = two_pi * (d.frequencies[0] > 0.0 ? d.frequencies[0] : m.initial_frequencies[0]);
      const bool mass = d.kind == DampingParams::Kind::ratio_mass_only;
      m.a0 = mass ? 2.0 * d.ratio * w : 0.0;
      m.a1 = mass ? 0.0 : 2.0 * d.ratio / w;
      break;
    }
    case DampingParams::Kind::ratio_auto:
    case DampingParams::Kind::ratio_two_frequencies: {
      const double w1 = two_pi * (d.kind == DampingParams::Kind::ratio_auto ? m.initial_frequencies[0]
                                                                            : d.frequencies[0]);
      const double w2 = two_pi * (d.kind == DampingParams::Kind::ratio_auto ? m.initial_frequencies[1]
                                                                            : d.frequencies[1]);
      m.a0 = 2.0 * d.ratio * w1 * w2 / (w1 + w2);
      m.a1 = 2.0 * d.ratio / (w1 + w2);
      break;
    }
  }

  if (m.plate.static_start &&
      (m.plate.release_tip_deflection != 0.0 || m.plate.release_tip_load.squaredNorm() > 0.0)) {
    const Vec u_rest = m.u;
    Vec2 load = m.plate.release_tip_load;
    if (m.plate.release_tip_deflection != 0.0) {
      // Secant iteration on the load for the requested tip deflection,
      // starting from beam theory (3 EI d / L^3).
      const double target = m.plate.release_tip_deflection;
      const double e_mod = m.solid.plane == PlaneMode::strain
                               ? m.solid.material.youngs_modulus /
                                     (1.0 - m.solid.material.poisson_ratio * m.solid.material.poisson_ratio)
                               : m.solid.material.youngs_modulus;
      const double ei = e_mod * std::pow(m.plate.thickness, 3) / 12.0;
      double p = 3.0 * ei * target / std::pow(m.plate.height, 3);
      for (int it = 0; it < 12; ++it) {
        m.u = u_rest;
        m.static_solve(0.0, Vec2(p, 0.0), 1);
        const double d_now = m.tip_of(m.u).x();
        if (std::abs(d_now - target) <= 1e-6 * std::abs(target)) break;
        SEICHE_CHECK(d_now != 0.0, "no tip response to the release load");
        p *= target / d_now;
      }
      load = Vec2(p, 0.0);
      m.plate.release_tip_load = load;
    } else {
      m.static_solve(0.0, load, 1);
    }
  }
  m.table_at_rest = false;
  m.initial_acceleration();
  m.u_trial = m.u;
  m.v_trial = m.v;
  m.trial_valid = false;
}

double PlateSystem::stable_dt() const {
  const Impl& m = *impl_;
  if (!(m.first_period > 0.0)) return std::numeric_limits<double>::infinity();
  return m.first_period / m.solid.steps_per_period;
}

void PlateSystem::step(double t, double dt) {
  solve_step(t, dt, {});
  accept_step();
}

void PlateSystem::record(TimeSeriesSink& out) const {
  const Impl& m = *impl_;
  const std::string s = series_suffix(static_cast<std::size_t>(m.index), m.plate.name);
  const Vec2 tip = tip_displacement();
  out.put("tip_displacement_x" + s, "m", tip.x());
  out.put("tip_displacement_y" + s, "m", tip.y());
  out.put("kinetic_energy_per_mass_solid" + s, "J/kg", kinetic_energy() / m.total_mass);
  out.put("strain_energy_solid" + s, "J/m", strain_energy());
  out.put("gravity_energy_solid" + s, "J/m", gravity_energy());
  out.put("newton_iterations" + s, "1", m.last_iterations);
  for (std::size_t k = 0; k < m.monitor_points.size(); ++k) {
    const PlateMonitor& mon = m.plate.monitors[k];
    const Impl::MonitorPoint& pt = m.monitor_points[k];
    double ue[18];
    m.cell_displacement(pt.cell, m.u, ue);
    Vec2 d = Vec2::Zero();
    for (int a = 0; a < m.n_cell_nodes; ++a) d += pt.n[a] * Vec2(ue[2 * a], ue[2 * a + 1]);
    out.put("displacement_x_" + mon.name, "m", d.x());
    out.put("displacement_y_" + mon.name, "m", d.y());
    if (mon.stress) {
      double F[2][2];
      gradient_from(pt.dn.data(), m.n_cell_nodes, ue, F);
      out.put("von_mises_stress_" + mon.name, "Pa", von_mises(m.cauchy_stress(F)));
    }
  }
}

std::vector<Snapshot> PlateSystem::snapshots() const {
  const Impl& m = *impl_;
  Snapshot s;
  s.name = m.plate.name;
  Field disp{"displacement", "m", 2, {}}, vel{"velocity", "m/s", 2, {}};
  for (int nd : m.vertex_nodes) {
    Vec2 d, w;
    for (int c = 0; c < 2; ++c) {
      const int e = m.node_eq[nd][c];
      d[c] = e >= 0 ? m.u[e] : 0.0;
      w[c] = e >= 0 ? m.v[e] : 0.0;
    }
    s.points.push_back({m.node_ref[nd].x() + d.x(), m.node_ref[nd].y() + d.y()});
    disp.data.insert(disp.data.end(), {d.x(), d.y()});
    vel.data.insert(vel.data.end(), {w.x(), w.y()});
  }
  for (const auto& q : m.cell_vertices)
    s.quads.push_back({m.node_to_vertex[q[0]], m.node_to_vertex[q[1]], m.node_to_vertex[q[2]],
                       m.node_to_vertex[q[3]]});
  s.point_fields = {disp, vel};
  // Cauchy stress sigma = F S F^T / J, averaged over the cell's Gauss points.
  // The stress as a 3 x 3 tensor, row-major (xx, xy, 0, xy, yy, 0, 0, 0, zz;
  // zz the out-of-plane stress of plane strain, 0 in plane stress), so that
  // ParaView and meshio read it as a tensor.
  Field cauchy{"cauchy_stress", "Pa", 9, {}}, mises{"von_mises_stress", "Pa", 1, {}};
  for (int c = 0; c < m.n_cells; ++c) {
    double ue[18];
    m.cell_displacement(c, m.u, ue);
    std::array<double, 4> sig{0, 0, 0, 0};  // xx, yy, xy, zz
    for (int q = 0; q < m.n_qp; ++q) {
      double F[2][2];
      m.deformation_gradient(c, q, ue, F);
      const std::array<double, 4> sq = m.cauchy_stress(F);
      for (int k = 0; k < 4; ++k) sig[k] += sq[k] / m.n_qp;
    }
    cauchy.data.insert(cauchy.data.end(), {sig[0], sig[2], 0.0, sig[2], sig[1], 0.0, 0.0, 0.0, sig[3]});
    mises.data.push_back(von_mises(sig));
  }
  s.cell_fields = {cauchy, mises};
  return {s};
}

void PlateSystem::describe(std::ostream& os) const {
  const Impl& m = *impl_;
  const int n_constrained = 2 * m.n_nodes - m.n_eq;
  os << m.label() << ": " << m.n_cells << " Q" << m.plate.degree << " cells (" << m.plate.n_thickness
     << " x " << m.plate.n_height << "), " << m.n_nodes << " nodes, " << m.n_eq << " free dofs ("
     << n_constrained << " clamped), " << m.n_qp << " Gauss points per cell\n";
  os << "  plane " << (m.solid.plane == PlaneMode::strain ? "strain" : "stress") << ", "
     << (m.solid.material.model == MaterialModel::saint_venant_kirchhoff ? "St. Venant-Kirchhoff"
                                                                          : "neo-Hookean")
     << ", E = " << m.solid.material.youngs_modulus << " Pa, nu = " << m.solid.material.poisson_ratio
     << ", rho = " << m.solid.material.density << " kg/m^3, mass " << m.total_mass << " kg/m\n";
  os << "  integrator: " << m.scheme.describe() << "; Newton: max " << m.solid.newton.max_iterations
     << " iterations, residual tolerance " << m.solid.newton.residual_tolerance
     << (m.solid.newton.reuse_factorization ? ", modified (factorisation reused)" : ", full") << "\n";
  os << "  Rayleigh damping: a0 = " << m.a0 << " 1/s, a1 = " << m.a1 << " s\n";
  os << "  lowest natural frequencies of the initial state" << (m.plate.static_start ? " (prestressed)" : "")
     << ":";
  for (double f : m.initial_frequencies) os << " " << std::setprecision(5) << f << " Hz";
  os << "\n  accuracy time step (first period / " << m.solid.steps_per_period << "): " << stable_dt()
     << " s\n";
  if (m.plate.release_tip_load.squaredNorm() > 0)
    os << "  released at t = 0 from a static free-edge load of (" << m.plate.release_tip_load.x() << ", "
       << m.plate.release_tip_load.y() << ") N/m\n";
}

void PlateSystem::finish(MetaSink& meta, const std::vector<double>& time,
                         const std::vector<std::pair<std::string, std::vector<double>>>& series) const {
  const Impl& m = *impl_;
  const std::string s = series_suffix(static_cast<std::size_t>(m.index), m.plate.name);
  // The run's largest tip displacement across the plate (x for a tip on the
  // top or bottom edge, y for one on a side edge), relative to the tank, and when.
  const bool side_tip = m.plate.tip_edge == PlateEdge::left || m.plate.tip_edge == PlateEdge::right;
  const std::string across = std::string("tip_displacement_") + (side_tip ? "y" : "x");
  for (const auto& [name, values] : series) {
    if (name != across + s || values.empty() || time.size() != values.size()) continue;
    std::size_t k = 0;
    for (std::size_t i = 1; i < values.size(); ++i)
      if (std::abs(values[i]) > std::abs(values[k])) k = i;
    meta.put("largest_" + across + s, values[k], "m");
    meta.put("time_of_largest_" + across + s, time[k], "s");
  }
  for (const auto& [name, values] : series) {
    if (name != "tip_displacement_x" + s) continue;
    // A tip on a side edge (a beam clamped at its end) moves along y: its x
    // history is the second-order axial motion and measures nothing.
    if (m.plate.tip_edge == PlateEdge::left || m.plate.tip_edge == PlateEdge::right) {
      const std::string side = "not measured: the tip is on a side edge (the period is measured on a tip that bends along x)";
      meta.put_text("measured_period_solid" + s, side);
      meta.put_text("measured_damping_ratio_solid" + s, side);
      continue;
    }
    // On the free motion only (after the table's last move): a forced
    // record's peaks are the forcing's.
    if (time.size() != values.size()) continue;
    const std::size_t i0 = analysis::free_motion_start(
        time, [&](double t) { return m.common.body_force.excitation->acceleration(t); });
    std::vector<double> tw, y;
    double lo = 0.0, hi = 0.0;
    for (std::size_t i = i0; i < values.size(); ++i) {
      tw.push_back(time[i]);
      y.push_back(values[i] - m.tip_equilibrium_x);
      lo = std::min(lo, y.back());
      hi = std::max(hi, y.back());
    }
    // Peaks of the free decay about the static equilibrium; the period of
    // the initial state sets the separation and the prominence filter (on
    // the free part's own swing) drops the ripples of higher modes right
    // after the release.
    analysis::PeakOptions opt;
    opt.min_separation = 0.5 * m.first_period;
    opt.min_prominence = 0.1 * std::max(hi, -lo);
    const bool free = y.size() >= 8;
    const auto period = free ? analysis::first_period_from_peaks(tw, y, opt) : std::nullopt;
    const auto zeta = free ? analysis::damping_ratio_log_decrement(tw, y, 0.0, opt, 3) : std::nullopt;
    const std::string why = i0 == time.size() ? "not measured: the table moves until the end of the record (no free motion)"
                            : !free           ? "not measured: fewer than 8 samples of free motion after the table stops"
                            : i0 > 0          ? "not measured: fewer than two peaks of free motion after the table stops"
                                              : "not measured: fewer than two peaks in the tip history";
    if (period) meta.put("measured_period_solid" + s, *period, "s");
    else meta.put_text("measured_period_solid" + s, why);
    if (zeta) meta.put("measured_damping_ratio_solid" + s, *zeta, "1");
    else meta.put_text("measured_damping_ratio_solid" + s,
                       period ? "not measured: too few peaks of free motion for a log decrement" : why);
  }
  meta.put("first_natural_frequency_solid" + s, m.initial_frequencies.empty() ? 0.0 : m.initial_frequencies[0],
           "Hz");
}

void PlateSystem::solve_static(double t, const Vec2& extra_tip_load, int n_increments) {
  impl_->static_solve(t, extra_tip_load, n_increments);
  impl_->t_accepted = t;
}

std::vector<double> PlateSystem::natural_frequencies(int n_modes) const { return impl_->frequencies(n_modes); }
void PlateSystem::set_tip_load(const Vec2& load) { impl_->tip_load = load; }
Vec2 PlateSystem::tip_displacement() const { return impl_->tip_of(impl_->u); }
Vec2 PlateSystem::tip_reference_position() const { return impl_->tip_ref; }
double PlateSystem::kinetic_energy() const { return 0.5 * impl_->v.dot(impl_->M * impl_->v); }
double PlateSystem::strain_energy() const {
  double e = 0.0;
  impl_->assemble(impl_->u, nullptr, false, impl_->t_accepted, &e);
  return e;
}
double PlateSystem::gravity_energy() const {
  const Vec2 g = impl_->common.body_force.gravity;
  return -(g.x() * impl_->f_body_x.dot(impl_->u) + g.y() * impl_->f_body_y.dot(impl_->u));
}
double PlateSystem::mass() const { return impl_->total_mass; }
int PlateSystem::newton_iterations() const { return impl_->last_iterations; }
int PlateSystem::n_factorizations() const { return impl_->n_factorizations; }
std::size_t PlateSystem::n_dofs() const { return static_cast<std::size_t>(impl_->n_eq); }
std::size_t PlateSystem::n_cells() const { return static_cast<std::size_t>(impl_->n_cells); }
double PlateSystem::rayleigh_alpha() const { return impl_->a0; }
double PlateSystem::rayleigh_beta() const { return impl_->a1; }
const PlateParams& PlateSystem::plate_params() const { return impl_->plate; }
double PlateSystem::last_relative_residual() const { return impl_->last_rel_residual; }

void PlateSystem::internal_force_and_tangent(const std::vector<double>& u, std::vector<double>& f_int,
                                             std::vector<double>& K_dense) const {
  const Impl& m = *impl_;
  const Vec U = Eigen::Map<const Vec>(u.data(), static_cast<Eigen::Index>(u.size()));
  Vec f;
  m.assemble(U, &f, true, 0.0, nullptr);
  f_int.assign(f.data(), f.data() + f.size());
  Eigen::MatrixXd K = Eigen::MatrixXd(m.KT);
  K_dense.resize(static_cast<size_t>(m.n_eq) * m.n_eq);
  for (int i = 0; i < m.n_eq; ++i)
    for (int j = 0; j < m.n_eq; ++j) K_dense[static_cast<size_t>(i) * m.n_eq + j] = K(i, j);
}

void PlateSystem::free_dof_coordinates(std::vector<Vec2>& position, std::vector<int>& component) const {
  const Impl& m = *impl_;
  position.assign(m.n_eq, Vec2::Zero());
  component.assign(m.n_eq, 0);
  for (int nd = 0; nd < m.n_nodes; ++nd)
    for (int c = 0; c < 2; ++c)
      if (m.node_eq[nd][c] >= 0) {
        position[m.node_eq[nd][c]] = m.node_ref[nd];
        component[m.node_eq[nd][c]] = c;
      }
}

void PlateSystem::set_displacement(const std::vector<double>& u) {
  Impl& m = *impl_;
  SEICHE_CHECK(static_cast<int>(u.size()) == m.n_eq, "displacement size differs from the free dofs");
  m.u = Eigen::Map<const Vec>(u.data(), m.n_eq);
  m.v.setZero(m.n_eq);
  m.a.setZero(m.n_eq);
  m.u_trial = m.u;
  m.v_trial = m.v;
  m.trial_valid = false;
  m.eff_valid = false;
}

}  // namespace seiche::solid
