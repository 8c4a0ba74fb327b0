// CoupledModel: SPH particles and one or more structures coupled through
// node-to-line contact (paper section 2.3, docs/physics.md section 4), as one
// seiche::Model for the application's time loop.
//
// One step [t, t + dt] is the list of named phases in CoupledModel::step
// (coupled_model.cc), the one statement of its order.
// The correction and the force are consistent with the leap-frog step: a
// force lambda n held over the step adds dt/2 lambda/m to the half-step
// velocity (moving the particle by dt^2 lambda / (2 m) = dx in the drift) and
// dt/2 lambda/m in the final kick, so the particle receives the impulse
// lambda n dt in total, equal and opposite to what the structure receives.
#pragma once

#include <deque>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "seiche/core/excitation.h"
#include "seiche/core/model.h"
#include "seiche/core/scene.h"
#include "seiche/coupler/detection.h"
#include "seiche/coupler/energy_budget.h"
#include "seiche/coupler/held_structure.h"
#include "seiche/coupler/interfaces.h"
#include "seiche/coupler/invader_block.h"
#include "seiche/coupler/rigid_wall.h"
#include "seiche/coupler/step_timing.h"

namespace seiche {
class ConfigNode;
}

namespace seiche::coupling {

/// One rigid wall of the `coupling.rigid_walls` list.
struct RigidWallParams {
  std::string name;
  std::vector<Vec2> vertices;  ///< counter-clockwise polygon at t = 0 (m)
  RigidMotion motion;
  double edge_length = std::numeric_limits<double>::infinity();  ///< m
};

/// The `coupling:` section (docs/coupler.md lists the keys).
struct CouplingParams {
  int active_set_max_iterations = 20;
  /// The coupler's dt limit keeps the largest displacement per step (particle
  /// speed plus boundary speed, times dt) below this fraction of the thinnest
  /// structure's thickness.
  double tunnelling_fraction = 0.25;
  /// Detection + block passes per step (a structure re-solved under new
  /// loads may sweep over particles that were not invaders before).
  int contact_passes = 3;
  /// Extra passes of the water's load per step: after the structures' final
  /// solve the water's last force pass is redone against their new position
  /// and they are solved again with the new load (0: one load evaluation per
  /// step, explicit; each pass costs one more fluid force pass).
  int load_iterations = 0;
  bool energy_budget = true;
  /// The structures start undeformed in the water and are bent into their
  /// initial shape over the first half of the water's settling
  /// (fluid.settle_time), held there for the second half: the water is
  /// pushed aside by the bend instead of being cut to the bent outline.
  bool bend_in = false;
  std::vector<RigidWallParams> rigid_walls;

  /// Reads and validates the section; walls must lie inside the tank over
  /// their whole motion.
  static CouplingParams read(const ConfigNode& section, const Tank& tank);
};

/// A structure and, optionally, the Model of the same object (for its own
/// time series, snapshots and dt limit; null for a bare Structure).
struct StructurePart {
  std::shared_ptr<Model> model;
  std::shared_ptr<Structure> structure;
};

/// The fluid side: ParticleSystem and, optionally, the Model of the same object.
struct FluidPart {
  std::shared_ptr<Model> model;
  std::shared_ptr<ParticleSystem> particles;
};

/// What the last step did (for tests and the time series).
struct CouplingStepReport {
  int n_invaders = 0;            ///< contacts detected
  int n_active = 0;              ///< contacts with lambda > 0
  double max_overlap = 0.0;      ///< largest penetration depth before correction (m)
  double max_residual_overlap = 0.0;  ///< largest depth left after the final structure solve (m)
  int active_set_iterations = 0; ///< summed over structures and passes
  int contact_passes = 0;        ///< detection + block passes this step
  int load_passes = 0;           ///< redone water force passes this step (coupling.load_iterations)
  std::vector<Vec2> force;       ///< total contact force on each structure (N/m)
  std::vector<Vec2> pressure_force;  ///< total force of the water's wall images on each structure (N/m)
  /// The same loads' moments (N m/m, counter-clockwise) about each rigid
  /// wall's pivot where it is now (RigidMotion::pivot); 0 for other structures.
  std::vector<double> moment, pressure_moment;
};

class CoupledModel final : public Model {
 public:
  /// Rigid walls of `params` are built here and appended after `structures`.
  CoupledModel(FluidPart fluid, std::vector<StructurePart> structures, CouplingParams params,
               BodyForce body_force);
  // The water's settling step calls back into this object.
  CoupledModel(const CoupledModel&) = delete;
  CoupledModel& operator=(const CoupledModel&) = delete;
  ~CoupledModel() override;

  double stable_dt() const override;
  /// Starts the fluid and structure models (fluid.settle_time settles the
  /// water against the structures where they start, or, with
  /// coupling.bend_in, while they bend into it).
  void start() override;
  /// The water's settling reports there (its own model's start).
  void set_start_progress(StartProgress progress) override;
  void step(double t, double dt) override;
  void record(TimeSeriesSink& out) const override;
  std::vector<Snapshot> snapshots() const override;
  void describe(std::ostream& os) const override;
  void finish(MetaSink& meta, const std::vector<double>& time,
              const std::vector<std::pair<std::string, std::vector<double>>>& series) const override;
  /// The water, every structure, and the coupler's own carry-over (last
  /// step's contact loads, the energy budget's sums).
  void save_state(StateArchive& out, const std::string& prefix) const override;
  void restore_state(const StateArchive& in, const std::string& prefix) override;

  /// The coupler's own dt limit (s): tunnelling_fraction * thickness / speed.
  double coupler_dt_limit() const;
  /// Thinnest wall of each structure (m), measured once on the initial boundary.
  const std::vector<double>& thickness() const { return thickness_; }
  /// Whether snapshots() carries each plate's outline with its nodal loads
  /// (`outline_<plate>`, output.plate_outlines); rigid walls' (`wall_<name>`)
  /// always come, as their only picture.
  void set_plate_outlines(bool on) { plate_outlines_ = on; }
  const std::vector<Contact>& last_contacts() const { return contacts_; }
  const std::vector<double>& last_multipliers() const { return lambda_; }
  const CouplingStepReport& last_report() const { return report_; }
  std::size_t n_structures() const { return structures_.size(); }
  const Structure& structure(std::size_t k) const { return *structures_[k].structure; }
  const ParticleSystem& particles() const { return *fluid_.particles; }

  /// Cumulative work (J/m) since t = 0 (energy_budget.h).
  const EnergyBudget& energy() const { return energy_; }
  /// Wall-clock seconds spent since construction, by part of the step.
  const StepTiming& timing() const { return timing_; }
  /// Kinetic energy of the water (J/m), from the particle system.
  double kinetic_energy_fluid() const;

 private:
  /// The water's walls where the given structures are (the structures, or held ones while the water settles).
  void set_barriers(const std::vector<const Structure*>& structures);
  void settling_step(double t, double dt);
  void release_held();
  BlockOptions block_options() const;  // the invader blocks' options (coupling.active_set_max_iterations)
  // The phases of step(), in its order.
  void predict(double t, double dt);
  void detect_invaders();
  void solve_invader_blocks(double t, double dt);
  void measure_residual_overlap();
  void correct_invaders(double dt);
  void final_kick(double t, double dt);
  void transfer_wall_load(double t, double dt);
  void accept();
  /// Blocks of all structures for contacts_ (into lambda_ and corrections_),
  /// structures re-solved under the new loads; returns the largest
  /// boundary-node move of the re-solves (m).
  double solve_blocks(double t, double dt);
  /// Adds newly found invaders to contacts_ and refreshes the others; true if any was new.
  bool merge_contacts(const std::vector<Contact>& found, const std::vector<Vec2>& x);

  FluidPart fluid_;
  std::vector<StructurePart> structures_;
  bool plate_outlines_ = false;
  std::vector<const Structure*> structure_ptrs_;
  std::deque<HeldStructure> held_;  // until the water has settled (fluid.settle_time) or the run resumed
  std::vector<const Structure*> held_ptrs_;
  CouplingParams params_;
  BodyForce body_force_;
  ContactDetector detector_;
  std::vector<double> thickness_;
  std::vector<const RigidWall*> rigid_;  // per structure: the rigid wall it is, or null
  std::vector<std::vector<NodalLoad>> loads_;  // last contact loads per structure
  // The water's loads through its wall images (ParticleSystem::barrier_loads)
  // at t and t - dt, per structure, and the load the structure is solved with
  // (sampled from them with its load_weights); which structure and nodes each
  // barrier of set_barriers() belongs to.
  std::vector<std::vector<NodalLoad>> pressure_now_, pressure_prev_, pressure_loads_;
  void sample_pressure(std::size_t k, double wa, const std::vector<NodalLoad>& a, double wb,
                       const std::vector<NodalLoad>& b);
  struct BarrierOwner {
    int structure, node_a, node_b;
  };
  std::vector<BarrierOwner> barrier_owner_;
  void collect_pressure_loads();
  std::vector<NodalLoad> with_pressure(std::size_t k, const std::vector<NodalLoad>& contact) const;
  std::vector<Contact> contacts_;
  std::vector<double> lambda_;
  std::vector<Vec2> corrections_;  // each contact's particle correction dx (m)
  std::vector<Contact> found_;     // detection of a later contact pass, or of a settling step
  CouplingStepReport report_;
  EnergyBudget energy_;
  StepTiming timing_;
};

/// Smallest distance (m) between a boundary node and a non-incident edge facing
/// it (outward normals more than 120 degrees apart): the wall thickness of a
/// thin plate, the short side of a rectangle. +inf if nothing faces.
double boundary_thickness(const Structure& s);

}  // namespace seiche::coupling
