// FluidModel's state for `seiche resume` (core/state.h): between two steps
// the particles in their current order (the order every sum runs in), the
// last force pass's rates the next step's first kick and drift read, and
// the counters and sums that carry over. Everything the next force pass
// rebuilds (neighbour data, images, ghosts) is left out.
#include <iostream>

#include "seiche/core/state.h"
#include "seiche/fluid/fluid_model.h"

namespace seiche::fluid {

namespace {

template <std::size_t K>
std::vector<double> flat(const std::vector<std::array<double, K>>& v) {
  std::vector<double> out;
  out.reserve(K * v.size());
  for (const auto& a : v) out.insert(out.end(), a.begin(), a.end());
  return out;
}

// A per-particle array that is empty when its option is off.
template <std::size_t K>
void unflat(const StateArchive& in, const std::string& key, std::size_t n, std::vector<std::array<double, K>>& v) {
  const std::vector<double>& f = in.get_none_or(key, K * n);
  v.resize(f.size() / K);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t k = 0; k < K; ++k) v[i][k] = f[K * i + k];
}

}  // namespace

void FluidModel::save_state(StateArchive& out, const std::string& p) const {
  SEICHE_CHECK(!in_step_, "a fluid state is saved between steps");
  out.put(p + "n_particles", static_cast<double>(pos_.size()));
  out.put(p + "pos", pos_);
  out.put(p + "vel", vel_);
  out.put(p + "acc", acc_);
  out.put(p + "xsph", xsph_);
  out.put(p + "mass", mass_);
  out.put(p + "rho", rho_);
  out.put(p + "drho", drho_);
  out.put(p + "max_mu", max_mu_);
  out.put_integers(p + "ids", ids_);
  out.put(p + "grad_L", flat(grad_L_));
  out.put(p + "grad_M", flat(grad_M_));
  out.put(p + "shift_grad", flat(shift_grad_));
  out.put(p + "dissipated", dissipated_);
  std::vector<double> loads;
  for (const auto& l : wall_loads_) loads.insert(loads.end(), {l.fa.x(), l.fa.y(), l.fb.x(), l.fb.y()});
  out.put(p + "wall_loads", loads);
  out.put(p + "work", std::vector<double>(work_, work_ + kTerms));
  out.put(p + "time", time_);
  out.put(p + "n_steps", static_cast<double>(n_steps_));
  out.put(p + "settled", settled_ ? 1.0 : 0.0);
  out.put(p + "n_settle_steps", static_cast<double>(n_settle_steps_));
  out.put(p + "n_reflections", static_cast<double>(n_reflections_));
  out.put(p + "a_max", a_max_);
  out.put(p + "mu_max", mu_max_);
  out.put(p + "n_threads", static_cast<double>(n_threads_));
}

void FluidModel::restore_state(const StateArchive& in, const std::string& p) {
  SEICHE_CHECK(!in_step_, "a fluid state is restored between steps");
  const std::size_t n = static_cast<std::size_t>(in.scalar(p + "n_particles"));
  if (n != pos_.size())
    throw RunError("the checkpoint holds " + std::to_string(n) + " particles, the scene makes " +
                   std::to_string(pos_.size()) + ": the scene is not the one the run was started with");
  pos_ = in.vec2(p + "pos", n);
  vel_ = in.vec2(p + "vel", n);
  acc_ = in.vec2(p + "acc", n);
  xsph_ = in.vec2(p + "xsph", n);
  mass_ = in.get(p + "mass", n);
  rho_ = in.get(p + "rho", n);
  drho_ = in.get(p + "drho", n);
  max_mu_ = in.get(p + "max_mu", n);
  ids_ = in.integers<int>(p + "ids", n);
  unflat(in, p + "grad_L", n, grad_L_);
  unflat(in, p + "grad_M", n, grad_M_);
  unflat(in, p + "shift_grad", n, shift_grad_);
  dissipated_ = in.get_none_or(p + "dissipated", n);
  const std::vector<double>& loads = in.get(p + "wall_loads", 4 * wall_loads_.size());
  for (std::size_t w = 0; w < wall_loads_.size(); ++w) {
    wall_loads_[w].fa = Vec2(loads[4 * w], loads[4 * w + 1]);
    wall_loads_[w].fb = Vec2(loads[4 * w + 2], loads[4 * w + 3]);
  }
  const std::vector<double>& work = in.get(p + "work", kTerms);
  std::copy(work.begin(), work.end(), work_);
  time_ = in.scalar(p + "time");
  n_steps_ = static_cast<std::int64_t>(in.scalar(p + "n_steps"));
  settled_ = in.scalar(p + "settled") != 0.0;
  n_settle_steps_ = static_cast<std::int64_t>(in.scalar(p + "n_settle_steps"));
  n_reflections_ = static_cast<std::int64_t>(in.scalar(p + "n_reflections"));
  a_max_ = in.scalar(p + "a_max");
  mu_max_ = in.scalar(p + "mu_max");
  const int threads = static_cast<int>(in.scalar(p + "n_threads"));
  if (threads != n_threads_)
    std::cerr << "seiche: warning: the run was started on " << threads << " thread(s) and goes on on " << n_threads_
              << ": its sums run in another order, so it will not repeat the uninterrupted run to the bit\n";
  // The next step's reordering (reorder_every) sorts by the cells of the
  // current positions, as the last neighbour search left them.
  all_x_.resize(n);
  all_y_.resize(n);
  for (std::size_t i = 0; i < n; ++i) all_x_[i] = pos_[i].x(), all_y_[i] = pos_[i].y();
  grid_.build(all_x_.data(), all_y_.data(), n);
}

}  // namespace seiche::fluid
