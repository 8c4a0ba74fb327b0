// Parameters of the WCSPH fluid, one struct per concern, read from the
// scene's `fluid:` section by read_fluid_params() (every key, unit, range and
// default is listed in docs/fluid.md).
#pragma once

#include <string>
#include <vector>

#include "seiche/core/types.h"
#include "seiche/fluid/kernel.h"

namespace seiche {
class ConfigNode;
struct SceneCommon;
}  // namespace seiche

namespace seiche::fluid {

/// Viscous term. `artificial`: Monaghan (1992) Pi_ij (seed paper Eq. 10-11);
/// `laminar`: Morris/Lo-Shao laminar viscosity with kinematic viscosity nu.
struct ViscosityParams {
  enum class Model { artificial, laminar };
  Model model = Model::artificial;
  double alpha = 1.0;    ///< linear coefficient (1), paper: 1
  double beta = 0.2;     ///< quadratic coefficient (1), paper: 0.2
  double eta2 = 0.001;   ///< eta^2 / h^2 (1), paper: 0.001
  double nu = 1.0e-6;    ///< kinematic viscosity for `laminar` (m^2/s)
};

/// One rectangle of water [lo, hi] (m, tank frame).
struct WaterBox {
  Vec2 lo{0.0, 0.0};
  Vec2 hi{0.0, 0.0};
};

/// A named point where something is measured (m).
struct NamedPoint {
  std::string name;
  Vec2 point{0.0, 0.0};
};

struct FluidParams {
  double density = 1000.0;        ///< rho0 (kg/m^3)
  double dx = 0.0015;             ///< initial particle spacing (m)
  KernelType kernel = KernelType::cubic_spline;  ///< the smoothing kernel (kernel.h); the paper's cubic spline
  double smoothing_ratio = default_smoothing_ratio(KernelType::cubic_spline);  ///< h / dx (1)
  double sound_speed = 0.0;       ///< c0 (m/s); 0 = auto: 10 sqrt(|g| H_max)
  double sound_speed_factor = 10.0;  ///< factor of the auto rule (1)
  double gamma = 7.0;             ///< Tait exponent (1)
  ViscosityParams viscosity;
  double xsph = 0.005;            ///< XSPH epsilon (1), paper: 0.005
  double cfl = 0.25;              ///< CFL number of the time-step limits (1)
  double delta = 0.0;             ///< delta-SPH density diffusion coefficient (1); 0 = off
  int shepard_every = 0;          ///< Shepard density re-initialisation every n steps; 0 = off
  int reorder_every = 100;        ///< reorder particles by cell every n steps; 0 = never
  std::vector<WaterBox> water;    ///< initial water rectangles
  int perturbation_mode = 0;      ///< sloshing mode n of the initial surface cos(n pi x / L); 0 = none
  double perturbation_amplitude = 0.0;  ///< its amplitude (m)
  std::vector<NamedPoint> gauges{{"left", {0.0, 0.0}}, {"right", {0.30, 0.0}}};  ///< x of level gauges (y unused)
  std::vector<NamedPoint> probes;       ///< pressure probes (m)
  double density_min_ratio = 0.5;  ///< rho/rho0 below this is a RunError (1)
  double density_max_ratio = 1.5;  ///< rho/rho0 above this is a RunError (1)
  int threads = 0;                 ///< OpenMP threads; 0 = all
  /// Pressure of the wall mirror particles: `mirror` = the particle's own
  /// (the paper), `hydrostatic` = continued with the body force (default).
  enum class WallPressure { hydrostatic, mirror };
  WallPressure wall_pressure = WallPressure::hydrostatic;
  /// Tangential condition of every wall the water sees (tank walls, and
  /// structures under `mirror` or `ghost`): `free_slip` (default) reverses
  /// only the normal velocity relative to the wall in the images and ghosts;
  /// `no_slip` reverses the whole relative velocity, v_g = 2 v_w - v (Adami,
  /// Hu & Adams 2012), so the viscous term acts as a wall friction.
  enum class Walls { free_slip, no_slip };
  Walls walls = Walls::free_slip;
  /// Kernel gradient correction of the pressure (with the artificial
  /// viscosity, which shares its term) and continuity terms.
  /// `none` (default, the paper): the plain symmetric form, whose moment
  /// sum_j V_j (x_j - x_i) (x) grad W_ij is 1.0145 I for the cubic spline at
  /// h = 1.33 dx, so a column at rest settles with its pressure 1.4 % low and
  /// the sloshing frequency drifts up as dx shrinks. `kernel`: grad W_ij
  /// replaced in both by (L_i + L_j)/2 grad W_ij (so energy stays conserved)
  /// with L_i the inverse of that moment (Bonet & Lok 1999); left out
  /// (L_i = I) at particles whose moment has an eigenvalue below 0.75, the
  /// free surface (Marrone et al. 2010). Not the default yet: it damps a
  /// low-dissipation water's sloshing more (docs/fluid.md).
  enum class GradientCorrection { none, kernel };
  GradientCorrection gradient_correction = GradientCorrection::none;
  /// Density of the free-surface particles (those whose kernel moment has
  /// an eigenvalue below 0.75, the bound of the gradient correction).
  /// `continuity` (default, the paper): as the continuity equation gives it,
  /// so a surface particle whose neighbours move away stretches, takes tension
  /// and, once it has left the water, can fall below any sane density.
  /// `no_tension`: held at rho0 or above at the start of each step, so the
  /// surface takes no tension (pressure >= 0 there) and a particle that leaves
  /// the water keeps rho0, as the free-surface density of Zhang, Hu & Adams
  /// (2017) does; the interior keeps its tension (water behind a moving
  /// structure follows it).
  enum class FreeSurface { continuity, no_tension };
  FreeSurface free_surface = FreeSurface::continuity;
  /// Particle shifting. `none` (default, the paper); `fickian`: each drift
  /// adds dr_i = -D sum_j [1 + 0.2 (W_ij / W(dx))^4] grad_i W_ij m_j / rho_j,
  /// D = 4 Ma c0 h dt with Ma = 0.1 (the delta+-SPH rule of Sun et al. 2017),
  /// which moves particles from crowded to sparse places and keeps a
  /// low-dissipation water from collapsing out of its initial lattice; at the
  /// free surface (the test above) only the part along the surface is kept.
  enum class Shifting { none, fickian };
  Shifting shifting = Shifting::none;
  /// Settling before t = 0 (s); 0 = none. The water is stepped under the
  /// body force of t = 0 with the structures held where they start, and
  /// stopped at every peak of its kinetic energy (kinetic damping), then
  /// starts at rest from the settled state: the lattice's misfit around a
  /// structure that starts deformed (a released plate) is worked out before
  /// the run instead of during it.
  double settle_time = 0.0;
  /// How the particles see a structure's boundary (plates, rigid walls) in
  /// their kernel sums: the name of a registered model (structure_boundary.h).
  /// `ghost` (default): fixed ghost particles in layers
  /// behind each face, moving with the structure, pressure extrapolated from
  /// the water that sees them (Adami et al. 2012), which also fill convex
  /// corners (docs/fluid.md, "Structure boundaries in the SPH sums");
  /// `mirror`: free-slip image particles across
  /// the nearest boundary edge, moving with the edge, pressure continued with
  /// the body force, and their force on the structure handed to the coupler;
  /// `none`: the structure is only a barrier no pair crosses and acts on the
  /// water through contact alone (the seed paper's coupling; its truncated
  /// kernels push the particles onto the faces, docs/fluid.md).
  std::string structure_boundary = "ghost";
  /// The water's energy budget by term (docs/fluid.md, "The energy budget"):
  /// the work of the artificial viscosity and of the density diffusion between
  /// particles, of the tank's images and of the no-tension surface hold, as
  /// time series beside the ghosts' work, and each particle's own share of the
  /// dissipation as a snapshot field. Off by default: it costs force-pass work.
  bool energy_terms = false;
};

/// Reads and validates the `fluid:` section (InputError with YAML path and line).
/// `structures` are closed counter-clockwise polygons that water must not fill.
FluidParams read_fluid_params(const ConfigNode& section, const SceneCommon& common,
                              const std::vector<std::vector<Vec2>>& structures = {});

/// c0 (m/s): `sound_speed`, or the automatic rule from the water's height.
double resolved_sound_speed(const FluidParams& p, const Vec2& gravity);

}  // namespace seiche::fluid
