// The two sides of a coupled run, as the coupler sees them. The coupler
// depends on these interfaces only; solid_dealii's PlateSystem
// (plate_structure.cc) and fluid_sph's FluidModel (fluid_model.cc,
// barriers.cc) implement them directly, and tests/ implement them with fakes.
//
// Call order: CoupledModel::step (coupled_model.cc) lists the phases of one
// coupled step [t, t + dt]. What each side sees of it:
//   ParticleSystem: begin_step, barrier_loads (the load at t), correct /
//     add_force for invaders, set_barriers and end_step, barrier_loads (the
//     load at t + dt), then per load pass set_barriers, redo_final_pass and
//     barrier_loads; set_barriers again at the step's end.
//   Structure: solve_step one or more times (each restarts from the accepted
//     state; compliance between them refers to the last), then accept_step.
//
// Why a Schur complement and not the solid's matrix assembled into the block:
// the invader block is tiny (tens of rows) and changes every step, while the
// plate's effective stiffness is fixed within a step and already factorised by
// the plate solver. Asking the solid for K_eff^-1 applied to a few nodal loads
// (compliance) reuses that factorisation, keeps the solid's matrix format
// private to it, and lets a rigid structure answer "zero".
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "seiche/core/errors.h"
#include "seiche/core/types.h"

namespace seiche {
class StateArchive;  // core/state.h
}  // namespace seiche

namespace seiche::coupling {

/// One straight boundary edge between two boundary nodes. Edges of a closed
/// boundary are listed counter-clockwise, so the outward normal of edge (a, b)
/// is (b - a) rotated by -90 degrees: n = (dy, -dx) / |b - a|.
struct BoundaryEdge {
  int a = 0;  ///< boundary node index ("F" in the paper)
  int b = 0;  ///< boundary node index ("S" in the paper)
};

/// A nodal load at a boundary node (N, in the 2D per-metre sense: N/m).
struct NodalLoad {
  int node = 0;
  Vec2 force{0.0, 0.0};
};

/// The structure side: an elastic plate (solid_dealii), a rigid wall (coupler/),
/// or a fake in tests.
class Structure {
 public:
  virtual ~Structure() = default;
  virtual std::string name() const = 0;

  // --- boundary (indices are boundary-node indices, 0 .. n_boundary_nodes()-1) ---
  virtual std::size_t n_boundary_nodes() const = 0;
  virtual const std::vector<BoundaryEdge>& boundary_edges() const = 0;
  /// Position at the start of the current step (m).
  virtual Vec2 position_old(int node) const = 0;
  /// Position of the current trial state (after the last solve_step) (m).
  virtual Vec2 position(int node) const = 0;
  /// Velocity of the current trial state (m/s).
  virtual Vec2 velocity(int node) const = 0;
  /// Where the node is in the structure's undeformed shape (m): a plate's
  /// mesh before its static start or release, a rigid wall where it is. The
  /// coupler bends the structure in from there while the water settles
  /// (coupling.bend_in).
  virtual Vec2 undeformed_position(int node) const { return position(node); }
  /// Acceleration of a structure whose motion is prescribed (m/s^2): the
  /// water's boundary continues its pressure into the structure with it
  /// (dp/dn = rho (b - a) . n). Zero for a structure that responds to its
  /// loads: its own trial acceleration, given explicitly to the water, feeds
  /// the water's added mass back to it within the step (docs/fluid.md,
  /// "Ghost particles": a released plate rings with step-to-step noise).
  virtual Vec2 prescribed_acceleration(int node) const {
    (void)node;
    return Vec2::Zero();
  }

  // --- one step ---
  /// Advance from the accepted state at t to a trial state at t + dt, with the
  /// given external loads on boundary nodes held over the step (added to the
  /// structure's own loads). Calling it again for the same step restarts from
  /// the accepted state. Throws RunError on failure.
  virtual void solve_step(double t, double dt, const std::vector<NodalLoad>& loads) = 0;
  /// Linear response of the trial state: boundary-node displacement increments
  /// du (size n_boundary_nodes()) produced by the extra loads, through the
  /// effective (time-discrete) tangent of the last solve_step. A rigid
  /// structure returns zeros.
  virtual void compliance(const std::vector<NodalLoad>& loads, std::vector<Vec2>& du) const = 0;
  /// Where in the step the structure's time scheme balances its loads: for a
  /// load known at t (f0) and at t + dt (f1) the load to pass to solve_step is
  /// old * f0 + now * f1 (Wilson-theta: 1 - theta, theta, an extrapolation to
  /// t + theta dt; Newmark: 0, 1; generalized-alpha: alpha_f, 1 - alpha_f).
  /// A load sampled anywhere else is a load lagging or leading the motion:
  /// lagging a restoring load (the water beside a plate) pumps energy into the
  /// structure (docs/coupler.md).
  /// Every structure states its own: there is no default, since a wrong one
  /// (the load at t + dt for Wilson-theta) runs without a sign of trouble.
  struct LoadWeights {
    double old = 0.0, now = 1.0;
  };
  virtual LoadWeights load_weights(double dt) const = 0;
  /// Make the trial state the accepted state. Before: a solve_step since the
  /// last accept_step (the plate, the rigid wall and the spring fake check it
  /// at run time and throw RunError otherwise; conformance case
  /// AcceptWithoutASolveIsRefused). After: position_old() == the accepted position().
  virtual void accept_step() = 0;
  /// Its accepted state between steps, for `seiche resume` (core/state.h;
  /// as Model::save_state). A structure that cannot be checkpointed says so.
  virtual void save_state(StateArchive& out, const std::string& prefix) const {
    (void)out;
    throw RunError("structure '" + name() + "' (" + prefix + ") cannot be checkpointed");
  }
  virtual void restore_state(const StateArchive& in, const std::string& prefix) {
    (void)in;
    throw RunError("structure '" + name() + "' (" + prefix + ") cannot be restored from a checkpoint");
  }
};

/// A straight segment (current positions) that fluid pairs must not cross:
/// one boundary edge of a structure, listed counter-clockwise like its edges
/// (so the fluid side is to the right of a -> b, along the outward normal).
/// The velocities and the owner let the fluid treat the edge as a moving wall.
struct Barrier {
  Vec2 a;
  Vec2 b;
  Vec2 va{0.0, 0.0};  ///< velocity of end a (m/s)
  Vec2 vb{0.0, 0.0};  ///< velocity of end b (m/s)
  Vec2 aa{0.0, 0.0};  ///< prescribed acceleration of end a (m/s^2)
  Vec2 ab{0.0, 0.0};  ///< prescribed acceleration of end b (m/s^2)
  int structure = 0;  ///< which structure the edge belongs to (edges of one structure form one closed outline)
};

/// The fluid's pressure and viscous force on one barrier (N/m), lumped at its
/// two ends: what the kernel interactions with the wall's image particles
/// push the wall with (equal and opposite to what they do to the water).
struct BarrierLoad {
  Vec2 fa{0.0, 0.0};
  Vec2 fb{0.0, 0.0};
};

/// The fluid side: fluid_sph's particles, or a scripted particle set in tests.
class ParticleSystem {
 public:
  virtual ~ParticleSystem() = default;
  virtual std::size_t n_particles() const = 0;
  /// Positions at the start of the step and after the drift (m), velocities
  /// after the drift (m/s), masses (kg per metre of width).
  virtual const std::vector<Vec2>& positions_old() const = 0;
  virtual const std::vector<Vec2>& positions() const = 0;
  virtual const std::vector<Vec2>& velocities() const = 0;
  virtual const std::vector<double>& masses() const = 0;

  /// First half kick and drift over [t, t + dt].
  virtual void begin_step(double t, double dt) = 0;
  /// Position and velocity correction of one particle (between drift and final kick).
  virtual void correct(std::size_t i, const Vec2& dx, const Vec2& dv) = 0;
  /// External force on one particle for the final kick of this step (N/m).
  virtual void add_force(std::size_t i, const Vec2& f) = 0;
  /// Segments that no kernel pair may cross (the structures' boundaries).
  virtual void set_barriers(const std::vector<Barrier>& barriers) = 0;
  /// The fluid's force on each barrier of the last set_barriers() call, from
  /// the last force pass (one entry per barrier, or empty when the particle
  /// system does not treat barriers as walls). The coupler applies the load
  /// of end_step to the structures in the same step (sampled with their
  /// load_weights) and as the next step's predictor; the water does not
  /// see the structures' answer to it within the step unless load passes
  /// are asked for (explicit, like the weakly-compressible pressure it
  /// comes from).
  virtual const std::vector<BarrierLoad>& barrier_loads() const {
    static const std::vector<BarrierLoad> none;
    return none;
  }
  /// Forces at the corrected positions and the final half kick.
  virtual void end_step(double t, double dt) = 0;
  /// After end_step(t, dt) and a new set_barriers(): take back the final half
  /// kick, redo the last force pass against the new barriers and kick again
  /// (the positions stay). Lets the coupler iterate the water's load on a
  /// structure with the structure's position within a step. Returns false
  /// (and does nothing) where the particle system cannot.
  virtual bool redo_final_pass(double t, double dt) {
    (void)t;
    (void)dt;
    return false;
  }
  /// Largest dt the fluid allows now (s).
  virtual double stable_dt() const = 0;
  /// The threads the particles' own loops run on; the coupler's loops over
  /// the particles (the invader detection) use as many.
  virtual int n_threads() const { return 1; }

  /// How long the particles settle before the first step (s), 0 if they do
  /// not. While they settle the coupler holds the structures (and may bend
  /// them in: coupling.bend_in) through set_settling_step.
  virtual double settle_time() const { return 0.0; }
  /// Called in each settling step between the drift and the force pass,
  /// with the settling time at the step's start and the step (s), as
  /// correct(), add_force() and set_barriers() are within a step: there the
  /// coupler keeps the particles out of the held structures and sets the
  /// barriers the force pass sees. A particle system that does not settle
  /// never calls it.
  virtual void set_settling_step(std::function<void(double t, double dt)> step) { (void)step; }
};

}  // namespace seiche::coupling
