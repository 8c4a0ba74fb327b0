// Measurements of the fluid state: gauges, probes, energies, output and the
// derived sloshing frequency.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>

#include "seiche/core/analysis.h"
#include "seiche/fluid/fluid_model.h"

namespace seiche::fluid {

double FluidModel::total_mass() const {
  // Summed in the order of the original ids, so reordering by cell leaves
  // the sum bitwise unchanged (mass is conserved exactly).
  std::vector<double> by_id(mass_.size());
  for (std::size_t i = 0; i < mass_.size(); ++i) by_id[ids_[i]] = mass_[i];
  double m = 0.0;
  for (double v : by_id) m += v;
  return m;
}

double FluidModel::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < pos_.size(); ++i) e += 0.5 * mass_[i] * vel_[i].squaredNorm();
  return e;
}

double FluidModel::potential_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < pos_.size(); ++i) e -= mass_[i] * body_.gravity.dot(pos_[i]);
  return e;
}

double FluidModel::internal_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < pos_.size(); ++i) e += mass_[i] * eos_.internal_energy(rho_[i]);
  return e;
}

double FluidModel::water_level(double x) const {
  // The level is where the kernel-summed volume fraction
  //   c(x, y) = sum_j (m_j / rho_j) W(|(x, y) - x_j|)
  // (about 1 inside the water and 1/2 on a flat free surface) drops to 1/2,
  // searched downwards from the highest particle near the gauge line. Mirror
  // particles are included, so a gauge on a wall sees a full kernel. A lone
  // droplet gives c < 0.3 and is not mistaken for the surface.
  if (n_all_ == 0) return 0.0;
  const double sup = kernel_.support();
  x = std::clamp(x, 0.0, tank_.length);
  const int cx = grid_.cell_x(x);
  double y_top = -std::numeric_limits<double>::infinity();
  for (int row = grid_.ny() - 1; row >= 0 && !std::isfinite(y_top); --row) {
    int b = 0, e = 0;
    grid_.row_slice(cx, row, b, e);
    for (int k = b; k < e; ++k)
      if (packed_.real[k] && std::abs(packed_.x[k] - x) < sup) y_top = std::max(y_top, packed_.y[k]);
  }
  if (!std::isfinite(y_top)) return 0.0;
  auto colour = [&](double y) {
    const int cy = grid_.cell_y(y);
    double c = 0.0;
    grid_.for_each_in_block(cx, cy, [&](int k) {
      const double dx = x - packed_.x[k], dy = y - packed_.y[k];
      const double r2 = dx * dx + dy * dy;
      if (r2 < sup * sup && packed_.src[k] >= 0) c += packed_.m[k] / rho_[packed_.src[k]] * kernel_.value(std::sqrt(r2));
    });
    return c;
  };
  const double step = 0.25 * params_.dx;
  double y_prev = y_top + sup;
  double c_prev = colour(y_prev);
  for (double y = y_prev - step; y > -step; y -= step) {
    const double yc = std::max(y, 0.0);
    const double c = colour(yc);
    if (c >= 0.5) {
      const double s = (0.5 - c_prev) / (c - c_prev);
      // Water against the lid: the lid's images would continue the water above it.
      return std::clamp(y_prev + s * (yc - y_prev), 0.0, tank_.height);
    }
    y_prev = yc;
    c_prev = c;
  }
  return 0.0;
}

double FluidModel::probe_pressure(const Vec2& p) const {
  // First-order moving least squares over real particles within 2h:
  // minimise sum_j W_j (P_j - a - g . (x_j - p))^2 and return a. A linear
  // field (hydrostatic) is reproduced exactly, also on a wall where the
  // kernel is cut in half; few neighbours fall back to a Shepard mean, none
  // (a probe in air) gives 0.
  const double sup = kernel_.support();
  const int cx = grid_.cell_x(p.x()), cy = grid_.cell_y(p.y());
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  double wsum = 0.0, wp = 0.0;
  int count = 0;
  grid_.for_each_in_block(cx, cy, [&](int k) {
    if (!packed_.real[k]) return;
    const double dx = packed_.x[k] - p.x(), dy = packed_.y[k] - p.y();
    const double r = std::sqrt(dx * dx + dy * dy);
    if (r >= sup) return;
    const double w = kernel_.value(r);
    const double pj = eos_.pressure(rho_[packed_.src[k]]);
    const Eigen::Vector3d basis(1.0, dx / sup, dy / sup);
    a += w * basis * basis.transpose();
    rhs += w * basis * pj;
    wsum += w;
    wp += w * pj;
    ++count;
  });
  if (count == 0 || wsum <= 0.0) return 0.0;
  if (count >= 6) {
    Eigen::FullPivLU<Eigen::Matrix3d> lu(a);
    lu.setThreshold(1e-6);
    if (lu.rank() == 3) return lu.solve(rhs)(0);
  }
  return wp / wsum;
}

std::int64_t FluidModel::n_pair_interactions() const {
  // Counted on demand (the benchmark asks once), so the force loop stays lean.
  const double sup2 = kernel_.support() * kernel_.support();
  const std::vector<int>& cell_of = grid_.cell_index();
  std::int64_t total = 0;
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    const int cell = cell_of[i];
    const int cx = cell % grid_.nx(), cy = cell / grid_.nx();
    grid_.for_each_in_block(cx, cy, [&](int k) {
      const double dx = all_x_[i] - packed_.x[k], dy = all_y_[i] - packed_.y[k];
      if (dx * dx + dy * dy < sup2) ++total;
    });
  }
  return total - static_cast<std::int64_t>(pos_.size());  // without the particle itself
}

std::vector<int> FluidModel::interacting_partners(std::size_t i) const {
  std::vector<int> out;
  const double sup2 = kernel_.support() * kernel_.support();
  const int cell = grid_.cell_index()[i];
  const int cx = cell % grid_.nx(), cy = cell / grid_.nx();
  const double xi = all_x_[i], yi = all_y_[i];
  const bool check = any_barrier_ && edges_.block_start[cell] != edges_.block_start[cell + 1];
  grid_.for_each_in_block(cx, cy, [&](int k) {
    const double dx = xi - packed_.x[k], dy = yi - packed_.y[k];
    if (dx * dx + dy * dy >= sup2) return;
    if (packed_.src[k] < 0) return;  // a structure's ghost
    if (packed_.real[k] && static_cast<std::size_t>(packed_.src[k]) == i) return;
    if ((check || packed_.kind[k] != EntryKind::particle) && !pair_allowed(xi, yi, cell, k)) return;
    out.push_back(packed_.src[k]);
  });
  return out;
}

double FluidModel::kernel_volume_sum(std::size_t i) const {
  double sum = 0.0;
  for_each_partner(i, [&](int k, double, double, double r2) { sum += packed_.m[k] / packed_.rho[k] * kernel_.value(std::sqrt(r2)); });
  return sum;
}

double FluidModel::bytes_per_particle() const {
  const std::size_t n = std::max<std::size_t>(1, pos_.size());
  std::size_t bytes = 0;
  for (const auto* v : {&pos_, &pos_old_, &vel_, &acc_, &xsph_, &ext_force_}) bytes += v->capacity() * sizeof(Vec2);
  for (const auto* v : {&mass_, &rho_, &rho_eval_, &drho_, &max_mu_, &all_x_, &all_y_, &all_vx_, &all_vy_, &all_rho_,
                        &packed_.x, &packed_.y, &packed_.vx, &packed_.vy, &packed_.rho, &packed_.m, &packed_.prho2, &packed_.c, &all_m_})
    bytes += v->capacity() * sizeof(double);
  for (const auto* v : {&ids_, &all_src_, &packed_.src}) bytes += v->capacity() * sizeof(int);
  bytes += packed_.real.capacity();
  bytes += (grid_.order().capacity() + grid_.cell_index().capacity()) * sizeof(int) * 2;  // + cursors
  return static_cast<double>(bytes) / static_cast<double>(n);
}

void FluidModel::record(TimeSeriesSink& out) const {
  for (const NamedPoint& g : params_.gauges) out.put("water_level_" + g.name, "m", water_level(g.point.x()));
  const double m = total_mass();
  const double ke = kinetic_energy();
  out.put("kinetic_energy_per_mass_fluid", "J/kg", m > 0.0 ? ke / m : 0.0);
  out.put("mechanical_energy_fluid", "J/m", ke + potential_energy() + internal_energy());
  if (boundary_->seeds_ghosts() && !edges_.walls.empty()) {
    // The structure ghosts' work on the water, kinetic and internal: against
    // the structures' work through their loads (work_pressure_structures), what
    // the boundary takes or gives (docs/fluid.md, "The energy budget").
    out.put("work_ghosts_kinetic_fluid", "J/m", work_[kGhostKinetic]);
    out.put("work_ghosts_internal_fluid", "J/m", work_[kGhostInternal]);
  }
  if (params_.energy_terms) {
    // The other terms of the water's budget (docs/fluid.md, "The energy budget").
    out.put("work_viscosity_fluid", "J/m", work_[kViscosity]);
    out.put("work_density_diffusion_fluid", "J/m", work_[kDiffusion]);
    out.put("work_images_kinetic_fluid", "J/m", work_[kImageKinetic]);
    out.put("work_images_internal_fluid", "J/m", work_[kImageInternal]);
    out.put("work_surface_hold_fluid", "J/m", work_[kSurfaceHold]);
    out.put("work_pressure_lag_fluid", "J/m", work_[kPressureLag]);
    out.put("work_shifting_fluid", "J/m", work_[kShifting]);
    out.put("work_xsph_fluid", "J/m", work_[kXsph]);
    out.put("potential_energy_fluid", "J/m", potential_energy());
    out.put("internal_energy_fluid", "J/m", internal_energy());
  }
  for (const NamedPoint& p : params_.probes) out.put("pressure_" + p.name, "Pa", probe_pressure(p.point));
  out.put("n_particles", "1", static_cast<double>(pos_.size()));
}

std::vector<Snapshot> FluidModel::snapshots() const {
  Snapshot s;
  s.name = "particles";
  const std::size_t n = pos_.size();
  s.points.resize(n);
  Field vel{"velocity", "m/s", 2, std::vector<double>(2 * n)};
  Field pressure{"pressure", "Pa", 1, std::vector<double>(n)};
  Field density{"density", "kg/m^3", 1, std::vector<double>(n)};
  Field id{"id", "1", 1, std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    s.points[i] = {pos_[i].x(), pos_[i].y()};
    vel.data[2 * i] = vel_[i].x();
    vel.data[2 * i + 1] = vel_[i].y();
    pressure.data[i] = eos_.pressure(rho_[i]);
    density.data[i] = rho_[i];
    id.data[i] = ids_[i];
  }
  s.point_fields = {std::move(vel), std::move(pressure), std::move(density), std::move(id)};
  if (params_.energy_terms) {
    // What each particle's pairs have dissipated since t = 0 (its half of each).
    Field lost{"dissipated_energy", "J/m", 1, std::vector<double>(n, 0.0)};
    for (std::size_t i = 0; i < std::min(n, dissipated_.size()); ++i) lost.data[i] = dissipated_[i];
    s.point_fields.push_back(std::move(lost));
  }
  return {std::move(s)};
}

void FluidModel::describe(std::ostream& os) const {
  const StepLimits lim = step_limits();
  const auto flags = os.flags();
  os << "fluid (WCSPH)\n"
     << "  particles            " << pos_.size() << " (" << n_excluded_sites_
     << " lattice sites left out by structures)\n"
     << "  images and ghosts    " << n_ghosts() << "\n"
     << std::setprecision(6)
     << "  mass                 " << total_mass() << " kg/m\n"
     << "  dx, h                " << params_.dx << " m, " << kernel_.h << " m (h/dx = " << params_.smoothing_ratio
     << ", " << (params_.kernel == KernelType::cubic_spline ? "cubic spline" : "Wendland C2") << ")\n"
     << "  c0                   " << eos_.c0 << " m/s" << (params_.sound_speed > 0.0 ? "" : " (auto: 10 sqrt(g H))")
     << ", B = " << eos_.stiffness() << " Pa, gamma = " << eos_.gamma << "\n"
     << "  viscosity            ";
  if (params_.viscosity.model == ViscosityParams::Model::laminar)
    os << "laminar, nu = " << params_.viscosity.nu << " m^2/s\n";
  else
    os << "artificial, alpha = " << params_.viscosity.alpha << ", beta = " << params_.viscosity.beta
       << ", eta^2 = " << params_.viscosity.eta2 << " h^2\n";
  os << "  xsph, delta, shepard " << params_.xsph << ", " << params_.delta << ", every " << params_.shepard_every
     << " steps\n"
     << "  wall images          "
     << (params_.wall_pressure == FluidParams::WallPressure::hydrostatic ? "hydrostatic pressure" : "mirror pressure")
     << ", " << (params_.walls == FluidParams::Walls::no_slip ? "no slip" : "free slip") << "\n"
     << "  pressure gradient    "
     << (params_.gradient_correction == FluidParams::GradientCorrection::kernel ? "kernel-corrected (Bonet & Lok)"
                                                                               : "uncorrected (the paper)")
     << "\n"
     << "  free surface         "
     << (params_.free_surface == FluidParams::FreeSurface::no_tension ? "no tension (density held at rho0 or above)"
                                                                      : "continuity density (the paper)")
     << "\n"
     << "  settling before t=0  " << params_.settle_time << " s (kinetic damping)\n"
     << "  particle shifting    "
     << (params_.shifting == FluidParams::Shifting::fickian ? "Fickian (delta+-SPH, Sun et al. 2017)" : "none (the paper)")
     << "\n"
     << "  structure boundary   "
     << boundary_->describe() << "\n"
     << "  dt limits            CFL " << lim.cfl << " s, force " << lim.force << " s, viscous " << lim.viscous
     << " s (cfl = " << params_.cfl << ")\n"
     << "  threads              " << n_threads_ << "\n";
  os.flags(flags);
}

namespace {

// Centred moving average over a time window (s), by prefix sums.
std::vector<double> moving_average(const std::vector<double>& t, const std::vector<double>& y, double window) {
  const std::size_t n = y.size();
  std::vector<double> prefix(n + 1, 0.0), out(n);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + y[i];
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (t[lo] < t[i] - 0.5 * window) ++lo;
    while (hi < n && t[hi] <= t[i] + 0.5 * window) ++hi;
    out[i] = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
  }
  return out;
}

}  // namespace

void FluidModel::finish(MetaSink& meta, const std::vector<double>& time,
                        const std::vector<std::pair<std::string, std::vector<double>>>& series) const {
  meta.put("fluid_n_particles", static_cast<double>(pos_.size()), "1");
  meta.put("fluid_n_excluded_sites", static_cast<double>(n_excluded_sites_), "1");
  meta.put("fluid_mass", total_mass(), "kg/m");
  meta.put("fluid_sound_speed", eos_.c0, "m/s");
  meta.put("fluid_smoothing_length", kernel_.h, "m");
  meta.put("fluid_wall_reflections", static_cast<double>(n_reflections_), "1");
  if (params_.settle_time > 0.0) meta.put("fluid_settle_steps", static_cast<double>(n_settle_steps_), "1");
  // The highest level at each gauge, and when.
  for (const NamedPoint& g : params_.gauges)
    for (const auto& [name, values] : series) {
      if (name != "water_level_" + g.name || values.empty() || values.size() != time.size()) continue;
      const auto top = std::max_element(values.begin(), values.end());
      meta.put("largest_water_level_" + g.name, *top, "m");
      meta.put("time_of_largest_water_level_" + g.name, time[static_cast<std::size_t>(top - values.begin())], "s");
    }
  for (const auto& full : series) {
    if (full.first != "water_level_left" || full.second.size() < 8 || time.size() != full.second.size()) continue;
    // On the free motion only (after the table's last move), and only if it
    // holds two cycles: a forced record's crossings are the forcing's.
    const std::size_t i0 =
        analysis::free_motion_start(time, [&](double t) { return body_.excitation->acceleration(t); });
    const auto why_not = [&](const std::string& reason) {
      for (const char* key : {"measured_sloshing_frequency", "sloshing_damping_ratio"})
        meta.put_text(key, "not measured: " + reason);
    };
    if (time.size() - i0 < 8) {
      why_not(i0 == time.size() ? "the table moves until the end of the record (no free motion)"
                                : "fewer than 8 samples of free motion after the table stops");
      continue;
    }
    const std::vector<double> tw(time.begin() + static_cast<long>(i0), time.end());
    const std::pair<std::string, std::vector<double>> s{
        full.first, std::vector<double>(full.second.begin() + static_cast<long>(i0), full.second.end())};
    // The first sloshing frequency and its damping: a damped sine with a
    // drifting mean fitted to the raw gauge (measured_sloshing_frequency,
    // sloshing_damping_ratio), started from the mean crossings of the gauge
    // smoothed by a centred 50 ms moving average (a symmetric filter:
    // crossing times are not shifted; particle noise on a weakly damped
    // gauge would otherwise add spurious crossings). Beside it, the
    // crossings about the record's mean, the spectral peak and the log
    // decrement of the peaks: the first and last are biased by the decay over
    // the record's incomplete last cycle and by the mean's drift, the
    // spectral peak on a few strongly damped cycles (+2 % on 4 cycles with
    // zeta = 0.08); docs/fluid.md, "Speed against error".
    const double level = analysis::mean_over_window(tw, s.second, tw.front(), tw.back());
    const std::vector<double> smooth = moving_average(tw, s.second, 0.05);
    const auto f = analysis::dominant_frequency_crossings(tw, smooth, level);
    if (!f || (tw.back() - tw.front()) * *f < 2.0) {
      why_not(i0 > 0 ? "fewer than two cycles of free motion after the table stops"
                     : "fewer than two cycles in the record");
      continue;
    }
    if (auto fit = analysis::fit_damped_sine(tw, s.second, *f)) {
      meta.put("measured_sloshing_frequency", fit->frequency, "Hz");
      meta.put("sloshing_damping_ratio", fit->damping_ratio, "1");
    } else {
      why_not("the damped sine's fit did not converge or left half of the signal");
    }
    meta.put("measured_sloshing_frequency_crossings", *f, "Hz");
    if (auto fd = analysis::dominant_frequency_dft(tw, s.second, 0.3, 5.0))
      meta.put("measured_sloshing_frequency_dft", *fd, "Hz");
    analysis::PeakOptions opt;
    opt.min_prominence = 0.25 * params_.dx;  // ignore particle-noise ripples
    opt.min_separation = 0.5 / 1.5;          // at most one peak per half of a first-mode period
    if (auto z = analysis::damping_ratio_log_decrement(tw, s.second, level, opt)) {
      meta.put("sloshing_damping_ratio_peaks", *z, "1");
      meta.put("sloshing_peak_ratio_per_cycle", std::exp(-2.0 * M_PI * *z / std::sqrt(1.0 - *z * *z)), "1");
    } else {
      meta.put_text("sloshing_damping_ratio_peaks", "not measured: too few peaks of free motion for a log decrement");
    }
  }
}

}  // namespace seiche::fluid
