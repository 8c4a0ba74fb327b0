// Weakly-compressible SPH water in a rigid rectangular tank (seed paper
// section 2.2, with the corrections of docs/physics.md section 3):
//   continuity  d rho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij   [+ delta-SPH, hydrostatic part removed]
//   momentum    d v_i/dt   = - sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij
//                            + b(t) + f_ext,i / m_i                 [or laminar viscosity]
//   XSPH        d r_i/dt   = v_i + eps sum_j (m_j / rho_bar_ij) (v_j - v_i) W_ij
//   Tait EOS, cubic spline or Wendland C2 kernel (support 2h), Monaghan artificial viscosity,
//   kick-drift-kick leap-frog, free-slip tank walls by mirror particles.
// The tank is the frame: b(t) = g - a_table(t) e_x (docs/physics.md section 1).
//
// 2D, per metre of width: masses are kg/m, forces N/m, energies J/m.
// Particle indices are stable between begin_step() and end_step(); every
// `reorder_every` steps begin_step() first reorders particles by cell for
// memory locality (ids() maps the current index to the original one).
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "seiche/core/model.h"
#include "seiche/core/scene.h"
#include "seiche/coupler/interfaces.h"
#include "seiche/fluid/cell_grid.h"
#include "seiche/fluid/eos.h"
#include "seiche/fluid/kernel.h"
#include "seiche/fluid/params.h"
#include "seiche/fluid/structure_boundary.h"

namespace seiche::fluid {

/// Time-step limits of the current state (s).
struct StepLimits {
  double cfl = 0.0;      ///< cfl * h / (c_max + max_ij |mu_ij|) (acoustic/viscous, Monaghan 1992)
  double force = 0.0;    ///< cfl * sqrt(h / max |a_i|)
  double viscous = 0.0;  ///< cfl * h^2 / nu (laminar model only; +inf otherwise)
  double min() const;
};

/// The terms of the water's energy budget (FluidModel's power_ and work_,
/// docs/fluid.md, "The energy budget").
enum EnergyTerm : int {
  kGhostKinetic,
  kGhostInternal,
  kViscosity,
  kDiffusion,
  kImageKinetic,
  kImageInternal,
  kSurfaceHold,
  kPressureLag,
  kShifting,
  kXsph,
  kTerms
};

struct ForcePass;  // a force pass's constants and outputs (fluid_model.cc)

class FluidModel final : public seiche::Model, public seiche::coupling::ParticleSystem {
 public:
  /// Generates the particles of params.water on a lattice of spacing dx,
  /// leaving out sites inside a structure polygon (closed, counter-clockwise,
  /// m) or closer than dx/2 to it, with hydrostatic initial density.
  FluidModel(const FluidParams& params, const SceneCommon& common,
             const std::vector<std::vector<Vec2>>& structures = {});

  // --- seiche::Model: a standalone run; step() = begin_step() + end_step() ---
  double stable_dt() const override;
  void start() override;
  /// The settling (fluid.settle_time) reports each of its steps there.
  void set_start_progress(StartProgress progress) override { start_progress_ = std::move(progress); }
  void step(double t, double dt) override;
  void record(TimeSeriesSink& out) const override;
  std::vector<Snapshot> snapshots() const override;
  void describe(std::ostream& os) const override;
  void finish(MetaSink& meta, const std::vector<double>& time,
              const std::vector<std::pair<std::string, std::vector<double>>>& series) const override;
  /// Between steps: the particles and what the next step reads (checkpoint.cc).
  void save_state(StateArchive& out, const std::string& prefix) const override;
  void restore_state(const StateArchive& in, const std::string& prefix) override;

  // --- seiche::coupling::ParticleSystem (the barrier and redo-pass methods in fluid_sph/src/barriers.cc; the stepping hooks in fluid_model.cc) ---
  std::size_t n_particles() const override { return pos_.size(); }
  const std::vector<Vec2>& positions_old() const override { return pos_old_; }
  const std::vector<Vec2>& positions() const override { return pos_; }
  /// Between begin_step and end_step: the half-step velocity used by the drift.
  const std::vector<Vec2>& velocities() const override { return vel_; }
  const std::vector<double>& masses() const override { return mass_; }
  void begin_step(double t, double dt) override;
  void correct(std::size_t i, const Vec2& dx, const Vec2& dv) override;
  /// The force f (N/m) enters the final half kick of this step: dv = dt/2 f / m.
  void add_force(std::size_t i, const Vec2& f) override;
  /// Barriers apply from the next force pass (end_step); set before the first
  /// step they also redo the initial rates.
  void set_barriers(const std::vector<seiche::coupling::Barrier>& barriers) override;
  /// The force of the last force pass on each barrier, from the structure
  /// boundary's images or ghosts (structure_boundary.h); empty with `none`.
  const std::vector<seiche::coupling::BarrierLoad>& barrier_loads() const override { return wall_loads_; }
  void end_step(double t, double dt) override;
  /// Not after a step that ended with a Shepard re-initialisation (it cannot
  /// be taken back): returns false there.
  bool redo_final_pass(double t, double dt) override;
  double settle_time() const override { return params_.settle_time; }
  void set_settling_step(std::function<void(double t, double dt)> step) override { settling_step_ = std::move(step); }

  // --- state and diagnostics ---
  const FluidParams& params() const { return params_; }
  const Kernel2D& kernel() const { return kernel_; }
  const TaitEos& eos() const { return eos_; }
  double h() const { return kernel_.h; }
  double c0() const { return eos_.c0; }
  double time() const { return time_; }
  std::int64_t n_steps() const { return n_steps_; }
  int n_threads() const override { return n_threads_; }
  const std::vector<double>& densities() const { return rho_; }
  const std::vector<Vec2>& accelerations() const { return acc_; }
  const std::vector<int>& ids() const { return ids_; }
  std::size_t n_excluded_sites() const { return n_excluded_sites_; }
  std::size_t n_ghosts() const { return n_all_ - pos_.size(); }
  /// Image particles across structure boundaries (mirror) or structure ghosts
  /// (ghost) in the last neighbour search, with their own tank-wall images.
  std::size_t n_structure_images() const { return n_structure_images_; }
  /// Ghost sites behind the structures' faces (structure_boundary: ghost).
  std::size_t n_structure_ghost_sites() const { return boundary_->n_sites(); }
  /// Particles reflected back after overshooting a wall by less than dx (see enforce_walls).
  std::int64_t n_wall_reflections() const { return n_reflections_; }
  StepLimits step_limits() const;
  double total_mass() const;
  double kinetic_energy() const;           ///< sum 1/2 m v^2 (J/m)
  double potential_energy() const;         ///< sum -m g . x (J/m), gravity only, floor = 0
  double internal_energy() const;          ///< sum m e(rho) (J/m), Tait elastic energy
  double mechanical_energy() const { return kinetic_energy() + potential_energy() + internal_energy(); }
  /// Free-surface height (m above the floor) on the vertical line at x (see docs/fluid.md).
  double water_level(double x) const;
  /// Pressure (Pa) at a point by a first-order moving-least-squares fit of the
  /// particle pressures within 2h (exact for a linear field, e.g. hydrostatic).
  double probe_pressure(const Vec2& p) const;
  /// Number of pair interactions (0 < r < 2h from a real particle, images included) at the current positions.
  std::int64_t n_pair_interactions() const;
  /// Seconds spent in neighbour search (ghosts, binning, packing) and in the
  /// force loop since construction (for the benchmark).
  double search_seconds() const { return t_search_; }
  double force_seconds() const { return t_force_; }
  /// Bytes held per particle by the solver's arrays (for the benchmark).
  double bytes_per_particle() const;
  /// Interacting partners of particle i (real indices; ghosts map to their source,
  /// barred pairs left out) at the current positions; for tests.
  std::vector<int> interacting_partners(std::size_t i) const;
  /// sum V_k W_ik over what particle i interacts with at the last neighbour
  /// search (itself, particles, images and ghosts): 1 where its kernel is
  /// full. For tests and diagnostics.
  double kernel_volume_sum(std::size_t i) const;

 private:
  void generate_particles(const std::vector<std::vector<Vec2>>& structures);
  void add_site(const Vec2& p, double top, double sx, double sy, const std::vector<std::vector<Vec2>>& structures,
                double g);
  void compute_rates(double t);  // neighbour search + force pass at pos_, vel_eval_, rho_eval_
  void predict_velocity(double dt);  // vel_eval_: the velocity at the step's end
  double predict_half_ = 0.0;        // > 0: the next search predicts vel_eval_ over it (s)
  std::vector<char> corrected_;      // 1: the contact moved the particle in this step (not predicted)
  void build_neighbour_data(const std::vector<double>& rho_for_pressure, double t);
  void add_entries_and_tank_images(const std::vector<NeighbourSeed>& seeds,
                                   const std::vector<double>& rho_for_pressure, const Vec2& body);
  void sort_neighbour_data();  // packed_, in the grid's cell order, from the all_* arrays
  template <bool kBarriers, int kVisc, KernelType kKernel, bool kBudget>
  void force_loop();
  // Its parts (fluid_model.cc, "The force pass").
  ForcePass make_force_pass();
  void clear_rates(const ForcePass& P);
  template <bool kBarriers, int kVisc, KernelType kKernel, bool kBudget>
  void sweep_band(const ForcePass& pass, int band, Vec2* my_walls, double* my_power) const;
  template <bool kBarriers, int kVisc, KernelType kKernel, bool kBudget>
  void particle_sums(const ForcePass& P, int cell, int cx, int cy, int ki, bool check, int y0, int y1,
                     const bool* lower_images, Vec2* my_walls, double* my_power) const;
  void finish_force_pass(const ForcePass& P);
  void split_bands(const ForcePass& P, int n_threads);
  template <KernelType kKernel>
  void force_loop_for(bool laminar);  // the force_loop for the barriers and viscosity model
  void shepard_filter();
  /// L_i of every real particle (fluid.gradient_correction: kernel): from a
  /// gather pass after packing, or from the moments the last force pass summed.
  void gather_gradient_correction();
  void update_gradient_correction();
  /// fluid.free_surface: no_tension: rho_i = max(rho_i, rho0) at the free surface.
  void hold_surface_density();
  /// fluid.shifting: fickian: the drift's shift of every particle (begin_step).
  void shift_particles(double dt);
  /// fluid.settle_time: steps the water to rest before the first step.
  void settle();
  /// b(t), or b(0) while settling.
  Vec2 body_at(double t) const { return body_(settling_ ? 0.0 : t); }
  void reorder_by_cell();
  void enforce_walls(double t);
  template <class Bad>
  std::size_t first_particle_where(Bad&& bad) const;
  void check_state(double t) const;
  /// Whether real particle i (at xi, yi, in `cell`) interacts with packed entry k:
  /// a particle or tank image unless the structure boundary bars the pair
  /// (StructureBoundary::pair_barred), a seeded entry if it sees it (sees).
  bool pair_allowed(double xi, double yi, int cell, int k) const;
  /// Calls fn(k, dx, dy, r2) for every packed entry k that real particle i
  /// interacts with at the last neighbour search (r = x_i - x_k, r2 < (2h)^2;
  /// i itself included, with r2 = 0): a gather, for the passes that are not
  /// the force pass.
  template <class Fn>
  void for_each_partner(std::size_t i, Fn&& fn) const {
    const int cell = grid_.cell_index()[i];
    const double xi = all_x_[i], yi = all_y_[i];
    const bool check = any_barrier_ && edges_.block_start[cell] != edges_.block_start[cell + 1];
    const double sup2 = kernel_.support() * kernel_.support();
    grid_.for_each_in_block(cell % grid_.nx(), cell / grid_.nx(), [&](int k) {
      const double dx = xi - packed_.x[k], dy = yi - packed_.y[k];
      const double r2 = dx * dx + dy * dy;
      if (r2 >= sup2) return;
      if ((check || packed_.kind[k] != EntryKind::particle) && !pair_allowed(xi, yi, cell, k)) return;
      fn(k, dx, dy, r2);
    });
  }
  [[noreturn]] void fail_particle(std::size_t i, const std::string& what, double t) const;

  FluidParams params_;
  Tank tank_;
  BodyForce body_;
  Kernel2D kernel_;
  TaitEos eos_;
  int n_threads_ = 1;
  double time_ = 0.0;
  std::int64_t n_steps_ = 0;
  bool in_step_ = false;
  double dt_safety_ = 1.0, fixed_dt_ = 0.0;  // the scene's time.dt_factor and time.dt, for settling
  bool settled_ = false;   // fluid.settle_time: done (or none asked)
  bool settling_ = false;  // within settle(): the body force of t = 0
  std::int64_t n_settle_steps_ = 0;
  std::function<void(double, double)> settling_step_;  // the coupler's part of a settling step (held structures)
  StartProgress start_progress_;  // the runner's progress line while settling
  double step_dt_ = 0.0;
  std::size_t n_excluded_sites_ = 0;
  std::int64_t n_reflections_ = 0;

  // Real particles.
  std::vector<Vec2> pos_, pos_old_, vel_, vel_eval_, acc_, xsph_, ext_force_;
  std::vector<double> mass_, rho_, rho_eval_, drho_, max_mu_;
  std::vector<int> ids_;

  // Real + mirror particles, packed in cell order for the force loop.
  CellGrid grid_;
  std::size_t n_all_ = 0;
  std::vector<double> all_x_, all_y_, all_vx_, all_vy_, all_rho_;
  std::vector<int> all_src_;
  PackedEntries packed_;               // the entries in cell order (structure_boundary.h)
  std::vector<char> cell_has_image_;  // per grid cell: holds a mirror image
  // Each entry's kind; a structure image's or ghost's barrier (the one it
  // was mirrored across or hangs from) and foot on it (0..1, for the loads).
  std::vector<EntryKind> all_kind_;
  std::vector<int> all_wall_;
  std::vector<double> all_eta_;
  std::size_t n_structure_images_ = 0;
  // Kernel gradient correction L_i (xx, xy, yx, yy) per real particle, and
  // the moment M_i (xx, xy, yy) the force pass sums for the next; empty when off.
  std::vector<std::array<double, 4>> grad_L_;
  std::vector<std::array<double, 3>> grad_M_;
  // Particle shifting (fluid.shifting: fickian): per real particle, the
  // weighted concentration gradient sum_j [1 + 0.2 (W_ij/W(dx))^4] grad_i W_ij V_j
  // (xy) and the plain one (zw, for the surface normal), from the last force
  // pass; empty when off.
  std::vector<std::array<double, 4>> shift_grad_;

  // The structures' edges (set_barriers) and the model of their boundary
  // in the sums (fluid.structure_boundary, structure_boundary.h), and the
  // force on each edge from the last force pass.
  StructureEdges edges_;
  std::unique_ptr<StructureBoundary> boundary_;
  bool any_barrier_ = false;
  FluidContext context() const { return {params_, kernel_, eos_, tank_, grid_, n_threads_}; }
  std::vector<seiche::coupling::BarrierLoad> wall_loads_;
  std::vector<Vec2> wall_buffer_;  // per thread: 2 loads per wall
  // Per colour, the first of each thread's bands in that colour's list (split_bands).
  std::vector<int> band_split_;
  std::vector<std::vector<int>> near_wall_;  // per thread: the particles within the support of a tank wall
  // The power the structure ghosts' pair forces put into the water (its
  // kinetic and its internal energy) in the last force pass, per thread
  // (padded to a cache line), and its integral over the steps: set beside
  // the structures' work, it shows what the boundary itself takes.
  // With fluid.energy_terms the same for the other terms (EnergyTerm), and
  // each particle's dissipation rate (its half of its pairs' viscous and
  // diffusive power) and its integral, the snapshot field.
  // (EnergyTerm, above the class, names the terms.)
  std::vector<double> power_buffer_;
  double power_[kTerms] = {};
  double work_[kTerms] = {};
  double work_step_[kTerms] = {};
  std::vector<double> dissipation_rate_, dissipation_step_, dissipated_;
  std::vector<std::vector<Vec2>> term_acc_;  // ghosts' [, viscosity's, images'] share of acc_
  void account_work(double dt, bool redo);
  void final_half_kick(double half);  // v += half (a + f/m), rho += half drho

  std::vector<Vec2> all_acc_;  // per entry of all_x_: a ghost's structure acceleration (else 0)
  std::vector<double> all_m_;         // mass of each entry (ghosts: volume until extrapolated)

  double t_search_ = 0.0, t_force_ = 0.0;
  double a_max_ = 0.0, mu_max_ = 0.0;  // of the last force pass
  Vec2 body_now_{0.0, 0.0};            // b(t) of the current force pass
};

/// Builds the fluid of a scene from its `fluid:` section. `structures` are
/// closed counter-clockwise polygons (plates, rigid walls) water must not fill.
/// A fixed `common.dt` above the fluid's stable limit is rejected (InputError).
std::shared_ptr<FluidModel> build_fluid(const seiche::ConfigNode& fluid_section, const seiche::SceneCommon& common,
                                        const std::vector<std::vector<Vec2>>& structures = {});

}  // namespace seiche::fluid
