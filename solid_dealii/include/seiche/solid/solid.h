// The deal.II plate solver, seen from the rest of seiche (no deal.II include:
// the implementation lives behind a pimpl in solid_dealii/src).
//
// Physics (paper section 2.1, docs/physics.md section 2): 2D total-Lagrangian
// elasticity, Green-Lagrange strain E = (F^T F - I)/2, St. Venant-Kirchhoff
// S = lambda tr(E) I + 2 mu E (or compressible neo-Hookean), plane strain by
// default, consistent tangent (material + geometric part), per metre of width.
// Semi-discrete equations  M a + C v + f_int(u) = f_ext(t)  with consistent
// mass M, Rayleigh damping C = a0 M + a1 K0 (K0: tangent of the initial,
// gravity-prestressed state, fixed for the run), loads: body force rho b(t) (b = g - a_table e_x, tank frame), dead
// edge tractions, a dead line load on the tip edge, and nodal loads from the
// coupler. Integrated by Wilson-theta / Newmark / generalized-alpha
// (time_integration.h) with Newton in every step.
//
// Units: SI; lengths m, forces per metre of width (N/m), stresses Pa.
#pragma once

#include <array>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "seiche/core/model.h"
#include "seiche/core/scene.h"
#include "seiche/core/types.h"
#include "seiche/coupler/interfaces.h"
#include "seiche/solid/time_integration.h"

namespace seiche {
class ConfigNode;
}

namespace seiche::solid {

enum class MaterialModel { saint_venant_kirchhoff, neo_hookean };
enum class PlaneMode { strain, stress };

struct MaterialParams {
  MaterialModel model = MaterialModel::saint_venant_kirchhoff;
  double youngs_modulus = 1.0e7;  ///< Pa
  double poisson_ratio = 0.3;     ///< 1, in [0, 0.5)
  double density = 2000.0;        ///< kg/m^3
};

/// Rayleigh damping C = alpha M + beta K0. Either from `ratio` at two
/// frequencies (or, with no frequencies given, at the plate's first two natural
/// frequencies), or mass-proportional at one frequency (the paper's "mu"), or
/// the two coefficients directly.
struct DampingParams {
  /// ratio_mass_only / ratio_stiffness_only: C = a0 M or a1 K with the ratio
  /// at frequencies[0] (0: the first natural frequency of the initial state);
  /// the others Rayleigh (a0 M + a1 K).
  enum class Kind { none, ratio_two_frequencies, ratio_auto, ratio_mass_only, ratio_stiffness_only, coefficients };
  Kind kind = Kind::none;
  double ratio = 0.0;                      ///< 1
  std::array<double, 2> frequencies{0, 0};  ///< Hz
  double alpha = 0.0;                      ///< 1/s
  double beta = 0.0;                       ///< s
};

struct NewtonParams {
  int max_iterations = 25;
  double residual_tolerance = 1e-8;  ///< relative to the step's first residual (or load)
  double update_tolerance = 1e-10;   ///< update norm relative to the plate height
  bool reuse_factorization = true;   ///< modified Newton: refactorise only when convergence slows
};

enum class PlateEdge { left = 0, right = 1, bottom = 2, top = 3 };

struct EdgeTraction {
  PlateEdge edge = PlateEdge::left;
  Vec2 traction{0.0, 0.0};  ///< Pa (N/m per m of reference edge length), dead load
};

/// A material point of a plate whose motion is recorded:
/// `displacement_x_<name>`, `displacement_y_<name>` (m) and, if asked,
/// `von_mises_stress_<name>` (Pa), interpolated with the element's shape
/// functions at `at`, given in the reference (undeformed) configuration.
struct PlateMonitor {
  std::string name;
  Vec2 at{0.0, 0.0};  ///< m, tank frame, reference configuration
  bool stress = false;
};

struct PlateParams {
  std::string name = "plate";
  double thickness = 0.003;       ///< m (along x)
  double height = 0.08;           ///< m (along y)
  Vec2 base_center{0.15, 0.0};    ///< m, middle of the bottom edge, tank frame
  int n_thickness = 4;            ///< elements through the thickness
  int n_height = 40;              ///< elements along the height
  int degree = 1;                 ///< 1 (bilinear) or 2 (biquadratic)
  std::array<bool, 4> clamped{false, false, true, false};  ///< indexed by PlateEdge
  /// The edge whose middle is the tip (reported, loaded by tip_load and the
  /// release): the one opposite a single clamped edge, else named by `tip`.
  PlateEdge tip_edge = PlateEdge::top;
  std::vector<EdgeTraction> tractions;
  Vec2 tip_load{0.0, 0.0};        ///< N/m, dead line load spread over the tip edge, constant
  bool static_start = true;       ///< start from static equilibrium under the loads at t = 0
  Vec2 release_tip_load{0.0, 0.0};  ///< N/m, extra tip-edge load of the static start, removed at t = 0
  double release_tip_deflection = 0.0;  ///< m along x; if != 0, release_tip_load is found to give it
  std::vector<PlateMonitor> monitors;
};

struct SolidParams {
  PlaneMode plane = PlaneMode::strain;
  MaterialParams material;
  IntegratorParams integrator;
  DampingParams damping;
  NewtonParams newton;
  int steps_per_period = 200;  ///< auto dt = first period / steps_per_period (accuracy, not stability)
  std::vector<PlateParams> plates;
};

/// Reads and validates the `solid:` section (every key; geometry against the
/// tank; plates must not overlap; a plate clamped at its base with a static
/// start must stand under its own weight). Throws InputError through ConfigNode.
SolidParams read_solid_params(const ConfigNode& solid_section, const SceneCommon& common);

/// The height (m) above which a plate clamped at its base buckles under its
/// own weight q = rho t g per unit width (Greenhill's column: 1.986
/// (E' I / q)^(1/3), E' the plane modulus); infinite if g <= 0.
double self_buckling_height(const SolidParams& solid, const PlateParams& plate, double g);

/// One elastic plate: a dry Model on its own and a coupling::Structure in
/// coupled runs.
class PlateSystem : public Model, public coupling::Structure {
 public:
  /// `index` is the plate's position in the scene (time-series suffix for index > 0).
  PlateSystem(const SolidParams& solid, int index, const SceneCommon& common);
  ~PlateSystem() override;
  PlateSystem(const PlateSystem&) = delete;
  PlateSystem& operator=(const PlateSystem&) = delete;

  /// The initial state: static equilibrium under the loads at t = 0 (plus the
  /// release load) if `static_start`, else the undeformed plate at rest; then
  /// the initial acceleration. Called by the builders; call again to restart.
  void initialize();

  // --- Model (dry run) ---
  double stable_dt() const override;
  void step(double t, double dt) override;  ///< solve_step(t, dt, {}) + accept_step()
  void record(TimeSeriesSink& out) const override;
  std::vector<Snapshot> snapshots() const override;
  void describe(std::ostream& os) const override;
  void finish(MetaSink& meta, const std::vector<double>& time,
              const std::vector<std::pair<std::string, std::vector<double>>>& series) const override;
  /// The accepted state, for Model and for coupling::Structure (checkpoint.cc).
  void save_state(StateArchive& out, const std::string& prefix) const override;
  void restore_state(const StateArchive& in, const std::string& prefix) override;

  // --- coupling::Structure (coupled run), in plate_structure.cc ---
  std::string name() const override;
  std::size_t n_boundary_nodes() const override;
  const std::vector<coupling::BoundaryEdge>& boundary_edges() const override;
  Vec2 position_old(int node) const override;
  Vec2 position(int node) const override;
  Vec2 velocity(int node) const override;
  Vec2 undeformed_position(int node) const override;
  void solve_step(double t, double dt, const std::vector<coupling::NodalLoad>& loads) override;
  void compliance(const std::vector<coupling::NodalLoad>& loads, std::vector<Vec2>& du) const override;
  LoadWeights load_weights(double dt) const override;
  void accept_step() override;

  // --- plate specifics (tests, benchmarks, the coupler's diagnostics) ---
  /// Static equilibrium under the loads at time t (body force b(t), tractions,
  /// tip load, `extra_tip_load`) by full Newton with load increments; becomes
  /// the accepted state at rest. Throws RunError if it fails or if the
  /// equilibrium is unstable (e.g. the plate buckles under its own weight).
  void solve_static(double t, const Vec2& extra_tip_load = Vec2::Zero(), int n_increments = 1);
  /// Lowest natural frequencies (Hz) of the accepted (prestressed) state, from
  /// K_T phi = omega^2 M phi by subspace iteration on the sparse factorisation.
  std::vector<double> natural_frequencies(int n_modes) const;
  void set_tip_load(const Vec2& load);             ///< N/m, dead, on the tip edge
  Vec2 tip_displacement() const;                   ///< m, middle of the tip edge (accepted state)
  Vec2 tip_reference_position() const;             ///< m
  double kinetic_energy() const;                   ///< J/m (accepted state)
  double strain_energy() const;                    ///< J/m (accepted state)
  /// Potential energy of gravity relative to the reference configuration (J/m): -g . (F_body u).
  double gravity_energy() const;
  double mass() const;                             ///< kg/m
  int newton_iterations() const;                   ///< of the last step
  int n_factorizations() const;                    ///< since construction
  std::size_t n_dofs() const;                      ///< free (unconstrained) dofs
  std::size_t n_cells() const;
  double rayleigh_alpha() const;                   ///< 1/s
  double rayleigh_beta() const;                    ///< s
  const PlateParams& plate_params() const;
  /// Max |residual| of the last converged step relative to its scale (diagnostics).
  double last_relative_residual() const;
  /// Internal force and tangent of a given free-dof displacement (for tests:
  /// tangent against finite differences). Sizes n_dofs(); K dense row-major.
  void internal_force_and_tangent(const std::vector<double>& u, std::vector<double>& f_int,
                                  std::vector<double>& K_dense) const;
  /// Reference positions of the free dofs' nodes (x of an x-dof, y of a y-dof) and
  /// their component (0 x, 1 y), for tests that impose fields.
  void free_dof_coordinates(std::vector<Vec2>& position, std::vector<int>& component) const;
  /// Sets the accepted displacement (free dofs), velocity zero (tests).
  void set_displacement(const std::vector<double>& u);

  struct Impl;
  /// The plate's data, for solid_dealii's own analyses (Impl is private to it).
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// One PlateSystem per entry of solid.plates, initialised.
std::vector<std::shared_ptr<PlateSystem>> build_plates(const SolidParams& params, const SceneCommon& common);
std::vector<std::shared_ptr<PlateSystem>> build_plates(const ConfigNode& solid_section, const SceneCommon& common);

/// The dry run: every plate of the section, each on its own.
std::unique_ptr<Model> build_dry_model(const ConfigNode& solid_section, const SceneCommon& common);
std::unique_ptr<Model> build_dry_model(const SolidParams& params, const SceneCommon& common);

}  // namespace seiche::solid
