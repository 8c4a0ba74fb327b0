// Linear hydro-elastic modes of a scene (`seiche modes`, docs/modes.md):
// the scene's deal.II plates linearised about their static state, coupled
// to inviscid, incompressible, irrotational water (a velocity potential on
// the water's domain, finite elements) with a linearised free surface.
//
//   [M_p + M_a] q'' + [K_p + rho g S] q = F a_table(t)
//
// q = (plate dofs, free-surface elevation). M_a is the water's added mass,
// rho B^T K_phi^+ B, from the potential's Neumann problem with the plates'
// and the surface's normal velocities as data; one volume constraint per
// connected body of water. The result: natural frequencies, mode shapes,
// their classification (plate or sloshing) by the share of strain energy,
// the added mass of each plate's first dry mode, and the steady response
// to a harmonic table acceleration.
#pragma once

#include <array>
#include <complex>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "seiche/core/scene.h"
#include "seiche/core/types.h"
#include "seiche/solid/solid.h"

namespace seiche::solid {

/// What `seiche modes` takes from a scene.
struct ModesScene {
  SceneCommon common;
  SolidParams solid;                              ///< its plates (none for a tank of water alone)
  double water_density = 1000.0;                  ///< kg/m^3
  double sound_speed = 0.0;                       ///< the SPH water's c0 (m/s), for rigid_translation_force's comparison
  std::vector<std::pair<Vec2, Vec2>> water;       ///< water boxes (lo, hi), m; plates and walls are cut out
  std::vector<std::pair<Vec2, Vec2>> rigid;       ///< axis-aligned rigid walls (lo, hi), m, held fixed in the modes
  std::vector<std::string> rigid_names;
  std::vector<std::pair<std::string, double>> gauges;  ///< level gauges (name, x in m)
};

struct ModesOptions {
  int count = 10;                 ///< modes to report
  double cell_size = 0.0;         ///< water cell edge (m); 0: the default (docs/modes.md)
  int degree = 2;                 ///< FE_Q degree of the potential
  /// phi = 0 on the still water line instead of the free-surface condition:
  /// the high-frequency (no-gravity-wave) limit, no sloshing modes.
  bool surface_potential_zero = false;
  /// The static state the plates are linearised about: under their buoyant
  /// weight (the submerged share of the weight less the displaced water's),
  /// their dry weight (as the SPH-FEM runs start), or unstressed.
  enum class Prestress { buoyant, dry, none };
  Prestress prestress = Prestress::buoyant;
};

/// The default water cell edge for a scene (m).
double default_modes_cell_size(const ModesScene& scene);

struct ModeInfo {
  double frequency = 0.0;               ///< Hz
  double plate_strain_fraction = 0.0;   ///< strain / (strain + free-surface gravity) energy, 0..1
  /// The mode scaled so that its largest tip or surface displacement is 1 mm:
  std::vector<double> tip_x;            ///< per plate, m
  double max_elevation = 0.0;           ///< largest |surface elevation|, m
  bool plate_dominated() const { return plate_strain_fraction >= 0.5; }
};

struct PlateModeSummary {
  std::string name;
  double dry_frequency = 0.0;        ///< Hz, the scene's plate alone (seiche check's number)
  double generalized_mass = 0.0;     ///< kg/m, first dry mode with unit tip displacement
  double added_mass = 0.0;           ///< kg/m, the same mode, water with phi = 0 on the surface
  double tip_reference_x = 0.0, tip_reference_y = 0.0;  ///< m
};

/// Fields of one mode, scaled as in ModeInfo.
struct ModeFields {
  std::vector<std::vector<Vec2>> plate_displacement;  ///< per plate, at its vertices (m)
  std::vector<double> surface_elevation;              ///< at surface_x (m)
  std::vector<double> pressure;                       ///< dynamic pressure at the water's vertices (Pa)
};

/// Meshes for output: the water's and each plate's vertices and quads.
struct ModesMeshes {
  std::vector<Vec2> water_vertices;
  std::vector<std::array<int, 4>> water_quads;
  std::vector<double> surface_x;  ///< m, ascending
  std::vector<std::vector<Vec2>> plate_vertices;
  std::vector<std::vector<std::array<int, 4>>> plate_quads;
};

struct FrequencyResponse {
  std::vector<double> frequency;                          ///< Hz
  std::vector<std::string> names;                         ///< "tip_x_<plate>", "level_<gauge>"
  std::vector<std::vector<std::complex<double>>> value;   ///< [quantity][frequency], m per m/s^2
};

/// A time history of the linear model: the free vibration after a release
/// (the plates start at rest in the static shape under the scene's release
/// tip load, or the load that gives the release tip deflection, the water at
/// rest with its surface flat), or the forced response from rest.
struct ReleaseResponse {
  std::vector<double> time;                  ///< s
  std::vector<std::string> names;            ///< "tip_x_<plate>", "level_<gauge>"
  std::vector<std::vector<double>> value;    ///< [quantity][time], m, about the static state
  std::vector<double> modal_amplitude;       ///< tip x of the first plate carried by each mode (m)
};

struct ModesSizes {
  int water_dofs = 0, water_cells = 0, plate_dofs = 0, surface_dofs = 0, unknowns = 0;
  double min_cell = 0.0, max_cell = 0.0;  ///< m
  double seconds_mesh = 0.0, seconds_added_mass = 0.0, seconds_eigen = 0.0;
};

class HydroelasticModes {
 public:
  /// Builds and solves. Throws InputError for a scene it cannot represent
  /// (a structure that is not an axis-aligned rectangle, a free vertical
  /// water side), RunError if a solve fails.
  HydroelasticModes(const ModesScene& scene, const ModesOptions& options);
  ~HydroelasticModes();
  HydroelasticModes(const HydroelasticModes&) = delete;
  HydroelasticModes& operator=(const HydroelasticModes&) = delete;

  const std::vector<ModeInfo>& modes() const;          ///< the `count` lowest, ascending
  const std::vector<PlateModeSummary>& plates() const;
  const ModesSizes& sizes() const;
  ModeFields fields(int mode) const;
  const ModesMeshes& meshes() const;
  /// Steady tip and gauge response per unit table acceleration, with the
  /// plates' Rayleigh damping and a modal damping ratio for the modes in
  /// proportion to their free-surface share of potential energy.
  FrequencyResponse response(double f0, double f1, int n, double sloshing_damping) const;
  /// The free vibration after the scene's release (its plates'
  /// `initial.release_tip_deflection` or `release_tip_load`), by modal
  /// superposition over every mode, at times 0, dt, ..., t_end. Damping: each
  /// mode's share of the plates' damping (the diagonal of Q^T C Q) plus the
  /// sloshing ratio as in response(); the coupling of modes through the
  /// damping is left out. Throws InputError if no plate is released.
  ReleaseResponse release(double t_end, double dt, double sloshing_damping) const;
  /// The response from rest to the scene's table motion (its `excitation`,
  /// sampled at dt, linear between the samples), by modal superposition over
  /// every mode, each mode integrated exactly for that load, at times 0, dt,
  /// ..., t_end: the plates start straight in their static state and the
  /// water at rest, as an SPH-FEM run does. Damping as in release(); the
  /// tip and gauges are about the static state; `modal_amplitude` is empty.
  ReleaseResponse forced(double t_end, double dt, double sloshing_damping) const;
  /// The water's horizontal force (N/m, time series "force_x") on rigid wall
  /// `structure` (numbered after the plates) moved as A (sin(2 pi f t + phi)
  /// - sin phi) along x from t = 0, the water at rest and its surface flat
  /// before: the wall's velocity jumps to A omega cos phi at t = 0, as an SPH
  /// run's does. Modal
  /// superposition over every mode, each integrated exactly (as forced());
  /// damping as in release(). The linear reference from rest for a rigid
  /// wall's load: near a sloshing mode the steady state of
  /// rigid_translation_force() is reached only after many cycles.
  ReleaseResponse rigid_sine_forced(int structure, double amplitude, double frequency, double phase, double t_end,
                                    double dt, double sloshing_damping) const;
  /// A velocity field of a rigid wall's wet faces (m/s per unit rate).
  using RigidField = std::function<Vec2(const Vec2&)>;
  /// The same for any rigid motion: the wall moves with the velocity s'(t)
  /// motion(x), s = sin(2 pi f t + phi) - sin phi, and each output is the
  /// water's generalised force for its virtual velocity field (V = (1, 0):
  /// the force along x, N/m; V = ez x (x - P): the moment about P, N m/m),
  /// named as given.
  ReleaseResponse rigid_sine_forced(int structure, const RigidField& motion,
                                    const std::vector<std::pair<std::string, RigidField>>& outputs, double frequency,
                                    double phase, double t_end, double dt, double sloshing_damping) const;
  /// Added mass (kg/m) of plate `plate` moving with the velocity field v(x)
  /// (per unit amplitude) on its wet faces, with phi = 0 on the still
  /// surface: rho * int phi dphi/dn ds.
  double added_mass(int plate, const std::function<Vec2(const Vec2&)>& velocity) const;
  /// The water's horizontal force on structure `structure` (the plates, then
  /// the rigid walls, in the scene's order) when its wet faces translate rigidly as X cos(2 pi f t) along x (the plate's own
  /// stiffness not involved), per unit X (N/m per m): with the free surface,
  /// so it includes the waves the motion raises. In phase with X in a closed,
  /// undamped tank; omega^2 times the frequency-dependent added mass. With a
  /// `sound_speed` (m/s) the water is compressible (Helmholtz), as a
  /// weakly-compressible SPH water with that c0 is.
  double rigid_translation_force(int structure, double frequency, double sound_speed = 0.0) const;
  /// The same for any rigid motion: the wet faces move as X cos(2 pi f t)
  /// motion(x), and the generalised force for the virtual velocity `output`
  /// (as in rigid_sine_forced), per unit X, in phase with X. Symmetric in
  /// the two fields (reciprocity).
  double rigid_harmonic_force(int structure, const RigidField& motion, const RigidField& output, double frequency,
                              double sound_speed = 0.0) const;
  /// The harmonic load of one rigid motion with its pressure on the wet
  /// faces: one solve for every output field.
  struct HarmonicLoad {
    std::vector<double> load;  ///< per output field, as rigid_harmonic_force()
    /// The wet faces' quadrature points: position (m), normal out of the
    /// water, weight (m), and the pressure there (Pa per unit X, in phase
    /// with X): the load is sum p normal weight.
    std::vector<Vec2> x, normal;
    std::vector<double> weight, pressure;
  };
  HarmonicLoad rigid_harmonic_load(int structure, const RigidField& motion, const std::vector<RigidField>& outputs,
                                   double frequency, double sound_speed = 0.0) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace seiche::solid
