// PlateSystem's state for `seiche resume` (core/state.h): the accepted
// displacement, velocity and acceleration, and the effective tangent that
// the modified Newton iteration goes on using (its values; it is factorised
// again on restore, which repeats the factor to the bit). Mesh, matrices and
// load vectors are rebuilt from the scene.
#include "plate_impl.h"
#include "seiche/core/state.h"

namespace seiche::solid {

namespace {
std::vector<double> to_std(const Vec& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
Vec to_eigen(const std::vector<double>& v) { return Eigen::Map<const Vec>(v.data(), static_cast<Eigen::Index>(v.size())); }
}  // namespace

void PlateSystem::save_state(StateArchive& out, const std::string& p) const {
  const Impl& m = *impl_;
  out.put(p + "u", to_std(m.u));
  out.put(p + "v", to_std(m.v));
  out.put(p + "a", to_std(m.a));
  out.put(p + "t_accepted", m.t_accepted);
  out.put(p + "n_steps", static_cast<double>(m.n_steps));
  out.put(p + "tip_load", std::vector<double>{m.tip_load.x(), m.tip_load.y()});
  out.put(p + "n_factorizations", static_cast<double>(m.n_factorizations));
  out.put(p + "eff_valid", m.eff_valid ? 1.0 : 0.0);
  const StepCoefficients& c = m.eff_coef;
  out.put(p + "eff_coef", std::vector<double>{c.c_u, c.c_v, c.c_a, c.w_old, c.w_new, c.du_new_dX});
  out.put(p + "eff_dt", m.eff_dt);
  out.put(p + "K_eff", m.eff_valid ? std::vector<double>(m.K_eff.valuePtr(), m.K_eff.valuePtr() + m.K_eff.nonZeros())
                                   : std::vector<double>{});
}

void PlateSystem::restore_state(const StateArchive& in, const std::string& p) {
  Impl& m = *impl_;
  const std::size_t n = static_cast<std::size_t>(m.n_eq);
  m.u = to_eigen(in.get(p + "u", n));
  m.v = to_eigen(in.get(p + "v", n));
  m.a = to_eigen(in.get(p + "a", n));
  m.u_trial = m.u;
  m.v_trial = m.v;
  m.a_trial = m.a;
  m.trial_valid = false;
  m.t_accepted = m.t_trial = in.scalar(p + "t_accepted");
  m.n_steps = static_cast<long>(in.scalar(p + "n_steps"));
  const std::vector<double>& tip = in.get(p + "tip_load", 2);
  m.tip_load = Vec2(tip[0], tip[1]);
  m.eff_valid = in.scalar(p + "eff_valid") != 0.0;
  if (m.eff_valid) {
    const std::vector<double>& c = in.get(p + "eff_coef", 6);
    m.eff_coef = StepCoefficients{c[0], c[1], c[2], c[3], c[4], c[5]};
    m.eff_dt = in.scalar(p + "eff_dt");
    if (m.K_eff.nonZeros() != m.M.nonZeros()) m.K_eff = m.M;
    const std::vector<double>& k = in.get(p + "K_eff", static_cast<std::size_t>(m.M.nonZeros()));
    std::copy(k.begin(), k.end(), m.K_eff.valuePtr());
    if (!m.eff_analyzed) {
      m.eff_solver.analyzePattern(m.K_eff);
      m.eff_analyzed = true;
    }
    m.eff_solver.factorize(m.K_eff);
    if (m.eff_solver.info() != Eigen::Success)
      throw RunError("the checkpoint's effective tangent of plate '" + name() + "' could not be factorised");
  }
  m.n_factorizations = static_cast<int>(in.scalar(p + "n_factorizations"));
}

}  // namespace seiche::solid
