// Reading the `solid:` section: every key through ConfigNode's validating
// getters, then the checks that need more than one value (damping
// combinations, geometry against the tank, overlapping plates), all before
// anything is built.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "seiche/core/config.h"
#include "seiche/core/format.h"
#include "seiche/core/limits.h"
#include "seiche/solid/solid.h"

namespace seiche::solid {

namespace {

const std::vector<std::string> kEdges = {"left", "right", "bottom", "top"};

PlateEdge edge_of(const std::string& s) {
  return static_cast<PlateEdge>(std::find(kEdges.begin(), kEdges.end(), s) - kEdges.begin());
}

MaterialParams read_material(const ConfigNode& n) {
  MaterialParams m;
  const std::string model = n.choice("model", {"saint_venant_kirchhoff", "neo_hookean"}, "saint_venant_kirchhoff");
  m.model = model == "neo_hookean" ? MaterialModel::neo_hookean : MaterialModel::saint_venant_kirchhoff;
  // Bounds far outside any solid (1 Pa to 1e13 Pa, 1e-3 to 1e6 kg/m^3): past
  // them the plate's matrices lose every digit and the run fails inside a solver.
  m.youngs_modulus = n.number("youngs_modulus", 1.0e7, Range::closed(1.0, 1.0e13));
  m.poisson_ratio = n.number("poisson_ratio", 0.3, Range{0.0, 0.5, false, true});
  m.density = n.number("density", 2000.0, Range::closed(1.0e-3, 1.0e6));
  return m;
}

IntegratorParams read_integrator(const ConfigNode& n) {
  IntegratorParams p;
  const std::string type = n.choice("type", {"wilson_theta", "newmark", "generalized_alpha"}, "wilson_theta");
  if (type == "wilson_theta") {
    p.type = IntegratorType::wilson_theta;
    // Unconditionally stable for theta >= 1.37 (Bathe sec. 9.4).
    p.theta = n.number("theta", 1.42, Range::closed(1.37, 2.0));
  } else if (type == "newmark") {
    p.type = IntegratorType::newmark;
  } else {
    p.type = IntegratorType::generalized_alpha;
    p.rho_inf = n.number("rho_inf", 0.8, Range::closed(0.0, 1.0));
  }
  return p;
}

DampingParams read_damping(const ConfigNode& n) {
  DampingParams d;
  const bool has_ratio = n.has("ratio");
  const bool has_coef = n.has("alpha") || n.has("beta");
  if (has_ratio && has_coef)
    n.fail(n.has("alpha") ? "alpha" : "beta",
           "give either ratio (with frequencies or frequency) or the coefficients alpha and beta, not both");
  if (has_coef) {
    d.kind = DampingParams::Kind::coefficients;
    d.alpha = n.number("alpha", 0.0, Range::non_negative());
    d.beta = n.number("beta", 0.0, Range::non_negative());
    return d;
  }
  if (!has_ratio) {
    d.kind = DampingParams::Kind::none;
    return d;
  }
  d.ratio = n.number("ratio", Range{0.0, 1.0, false, true});
  if (n.has("frequencies") && n.has("frequency"))
    n.fail("frequency", "give frequencies [f1, f2] (Rayleigh) or frequency f (mass-proportional), not both");
  if (n.has("frequencies")) {
    const auto f = n.numbers("frequencies", Range::positive(), 2, 2);
    if (!(f[1] > f[0])) n.fail("frequencies", "the second frequency must be larger than the first");
    d.kind = DampingParams::Kind::ratio_two_frequencies;
    d.frequencies = {f[0], f[1]};
  } else if (n.has("frequency") || n.has("proportional_to")) {
    // The ratio at one frequency: the given one, or (0 here) the plate's
    // first natural frequency in its initial state.
    const std::string prop = n.choice("proportional_to", {"mass", "stiffness"}, "mass");
    d.kind = prop == "mass" ? DampingParams::Kind::ratio_mass_only : DampingParams::Kind::ratio_stiffness_only;
    d.frequencies = {n.has("frequency") ? n.number("frequency", Range::positive()) : 0.0, 0.0};
  } else {
    d.kind = DampingParams::Kind::ratio_auto;
  }
  return d;
}

NewtonParams read_newton(const ConfigNode& n) {
  NewtonParams p;
  p.max_iterations = n.integer("max_iterations", 25, 1, 1000);
  p.residual_tolerance = n.number("residual_tolerance", 1e-8, Range::open(0.0, 1.0));
  p.update_tolerance = n.number("update_tolerance", 1e-10, Range::open(0.0, 1.0));
  p.reuse_factorization = n.boolean("reuse_factorization", true);
  return p;
}

PlateParams read_plate(const ConfigNode& n, int index, const MaterialParams& mat) {
  PlateParams p;
  p.name = n.text("name", index == 0 ? std::string("plate") : "plate" + std::to_string(index + 1));
  if (!valid_series_name(p.name))
    n.fail("name", "allowed: letters, digits and '_' (it becomes a time-series suffix)");
  p.thickness = n.number("thickness", Range::closed(1.0e-6, 1.0e3));  // 1 um to 1 km
  p.height = n.number("height", Range::closed(1.0e-6, 1.0e3));
  p.base_center = n.vec2("base_center");
  const auto el = n.integers("elements", 1, 1000, 2, 2);
  p.n_thickness = el[0];
  p.n_height = el[1];
  p.degree = n.integer("degree", 1, 1, 2);
  {
    // Before the mesh is made: the plate's dofs, and roughly what a run
    // holds for them: per dof a few thousand values of quadrature data and
    // matrices, and 16 values per node of the band 2 (degree * the smaller
    // element count + 1) that the Cuthill-McKee ordering leaves (the direct
    // factor and its work copies). Measured: 4 x 40 -> 40 x 400 bilinear adds
    // 617 MB to `seiche check`, this estimate says 870 MB.
    const double nodes = (p.degree * p.n_thickness + 1.0) * (p.degree * p.n_height + 1.0);
    const double dofs = 2.0 * nodes;
    const double band = 2.0 * (p.degree * std::min(p.n_thickness, p.n_height) + 1.0);
    const double bytes = 8.0 * dofs * (2000.0 + 16.0 * band);
    if (bytes > memory_limit_bytes())
      n.fail("elements", "a plate of " + format_number(dofs, 4) + " dofs needs " + memory_estimate_exceeds(bytes));
  }
  std::vector<std::string> clamped = n.has("clamped") ? n.texts("clamped") : std::vector<std::string>{"bottom"};
  if (!n.has("clamped")) n.accept("clamped");
  if (clamped.empty()) n.fail("clamped", "at least one edge must be clamped; allowed: any of left, right, bottom, top");
  p.clamped = {false, false, false, false};
  for (const auto& c : clamped) {
    if (std::find(kEdges.begin(), kEdges.end(), c) == kEdges.end())
      n.fail("clamped", "'" + c + "' names no edge; allowed: any of left, right, bottom, top");
    if (p.clamped[static_cast<int>(edge_of(c))]) n.fail("clamped", "edge '" + c + "' listed twice");
    p.clamped[static_cast<int>(edge_of(c))] = true;
  }
  // The tip: the middle of the edge opposite the one clamped edge (a
  // cantilever's free end), or of the edge the scene names, which it must
  // when two or more edges are clamped.
  if (n.has("tip")) {
    const std::string t = n.choice("tip", kEdges);
    p.tip_edge = edge_of(t);
    if (p.clamped[static_cast<int>(p.tip_edge)])
      n.fail("tip", "edge '" + t + "' is clamped: the tip is the middle of an edge that moves");
  } else if (clamped.size() == 1) {
    static const PlateEdge opposite[4] = {PlateEdge::right, PlateEdge::left, PlateEdge::top, PlateEdge::bottom};
    p.tip_edge = opposite[static_cast<int>(edge_of(clamped[0]))];
  } else {
    n.fail("clamped", "with two or more edges clamped the tip is ambiguous: name its edge with tip: left, right, "
                      "bottom or top");
  }
  if (auto tr = n.optional_child("tractions")) {
    for (const auto& t : tr->elements()) {
      EdgeTraction e;
      e.edge = edge_of(t.choice("edge", kEdges));
      e.traction = t.vec2("traction");
      p.tractions.push_back(e);
    }
  }
  p.tip_load = n.vec2("tip_load", Vec2::Zero());
  if (auto in = n.optional_child("initial")) {
    p.static_start = in->boolean("static", true);
    p.release_tip_load = in->vec2("release_tip_load", Vec2::Zero());
    p.release_tip_deflection = in->number("release_tip_deflection", 0.0,
                                          Range::closed(-0.5 * p.height, 0.5 * p.height));
    // Both keys may be written (a run's stored scene holds both, one of them
    // zero); two releases at once are refused.
    if (p.release_tip_load.squaredNorm() > 0.0 && p.release_tip_deflection != 0.0)
      in->fail("release_tip_deflection", "give release_tip_load or release_tip_deflection, not both");
    const bool side_tip = p.tip_edge == PlateEdge::left || p.tip_edge == PlateEdge::right;
    if (side_tip && (p.release_tip_load.squaredNorm() > 0 || p.release_tip_deflection != 0))
      in->fail(p.release_tip_deflection != 0 ? "release_tip_deflection" : "release_tip_load",
               "a release bends the tip along x, as on a top or bottom tip edge; this plate's tip is on a side edge");
    if (!p.static_start && (p.release_tip_load.squaredNorm() > 0 || p.release_tip_deflection != 0))
      in->fail("static", "a release from a tip load needs the static start (static: true)");
  }
  if (auto mon = n.optional_child("monitors")) {
    if (!mon->is_sequence()) n.fail("monitors", "must be a list of {name: <text>, at: [x, y]} (stress: true adds the von Mises stress)");
    const double x0 = p.base_center.x() - 0.5 * p.thickness, y0 = p.base_center.y();
    const double tol = 1e-9 * std::max(p.thickness, p.height);
    for (const ConfigNode& e : mon->elements()) {
      PlateMonitor m;
      m.name = e.text("name");
      if (!valid_series_name(m.name)) e.fail("name", "allowed: letters, digits and '_' (it becomes a time-series suffix)");
      m.at = e.vec2("at");
      const double x = m.at.x() - x0, y = m.at.y() - y0;
      if (x < -tol || x > p.thickness + tol || y < -tol || y > p.height + tol)
        e.fail("at", "point outside plate '" + p.name + "' ([" + fmt(x0) + ", " + fmt(x0 + p.thickness) + "] x [" +
                         fmt(y0) + ", " + fmt(y0 + p.height) + "] m, its reference shape)");
      m.stress = e.boolean("stress", false);
      p.monitors.push_back(m);
    }
  }
  (void)mat;
  return p;
}

}  // namespace

SolidParams read_solid_params(const ConfigNode& s, const SceneCommon& common) {
  SolidParams p;
  p.plane = s.choice("plane", {"strain", "stress"}, "strain") == "strain" ? PlaneMode::strain : PlaneMode::stress;
  if (auto m = s.optional_child("material")) {
    p.material = read_material(*m);
  } else {
    s.fail("material", "required: {model, youngs_modulus, poisson_ratio, density}");
  }
  if (p.material.model == MaterialModel::neo_hookean && p.plane == PlaneMode::stress)
    s.child("material").fail("model", "neo_hookean is implemented for plane strain only; allowed with plane: stress: saint_venant_kirchhoff");
  if (auto i = s.optional_child("integrator")) p.integrator = read_integrator(*i);
  if (auto d = s.optional_child("damping")) p.damping = read_damping(*d);
  if (auto nn = s.optional_child("newton")) p.newton = read_newton(*nn);
  p.steps_per_period = s.integer("steps_per_period", 200, 10, 1000000);

  const ConfigNode plates = s.child("plates");
  const auto list = plates.elements();
  if (list.empty()) s.fail("plates", "at least one plate is required");
  std::set<std::string> names, monitor_names;
  for (int i = 0; i < static_cast<int>(list.size()); ++i) {
    const ConfigNode& n = list[i];
    PlateParams pl = read_plate(n, i, p.material);
    if (!names.insert(pl.name).second) n.fail("name", "plate name '" + pl.name + "' is used twice");
    for (std::size_t k = 0; k < pl.monitors.size(); ++k)
      if (!monitor_names.insert(pl.monitors[k].name).second)
        n.child("monitors").elements()[k].fail("name", "monitor name '" + pl.monitors[k].name +
                                                            "' is used twice (monitor names are unique across plates)");
    const double x0 = pl.base_center.x() - 0.5 * pl.thickness, x1 = x0 + pl.thickness;
    const double y0 = pl.base_center.y(), y1 = y0 + pl.height;
    const double tol = 1e-12 * std::max(common.tank.length, common.tank.height);
    if (!common.tank.contains(Vec2(x0, y0), tol) || !common.tank.contains(Vec2(x1, y1), tol))
      n.fail("base_center", "plate [" + fmt(x0) + ", " + fmt(x1) + "] x [" + fmt(y0) + ", " + fmt(y1) +
                                "] m does not fit in the tank [0, " + fmt(common.tank.length) + "] x [0, " +
                                fmt(common.tank.height) + "] m");
    for (int j = 0; j < i; ++j) {
      const PlateParams& o = p.plates[j];
      const double ox0 = o.base_center.x() - 0.5 * o.thickness, ox1 = ox0 + o.thickness;
      const double oy0 = o.base_center.y(), oy1 = oy0 + o.height;
      if (std::min(x1, ox1) - std::max(x0, ox0) > tol && std::min(y1, oy1) - std::max(y0, oy0) > tol)
        n.fail("base_center", "plate '" + pl.name + "' overlaps plate '" + o.name + "' ([" + fmt(ox0) +
                                  ", " + fmt(ox1) + "] x [" + fmt(oy0) + ", " + fmt(oy1) + "] m)");
    }
    // A static start needs a stable straight equilibrium: a plate clamped at
    // its base only, taller than its self-buckling height under the body
    // force's downward part at t = 0, has none (the solver would stop).
    const double g_down = -common.body_force(0.0).y();
    const bool base_only = pl.clamped[static_cast<int>(PlateEdge::bottom)] &&
                           std::count(pl.clamped.begin(), pl.clamped.end(), true) == 1;
    const double l_cr = self_buckling_height(p, pl, g_down);
    if (pl.static_start && base_only && pl.height > l_cr)
      n.fail("height", "plate '" + pl.name + "' buckles under its own weight: clamped at its base it stands up to " +
                           format_number(l_cr, 4) + " m (1.986 (E' I / q)^(1/3), Greenhill); make it shorter, stiffer or "
                           "lighter, or start it with initial.static: false");
    p.plates.push_back(pl);
  }
  return p;
}

double self_buckling_height(const SolidParams& solid, const PlateParams& plate, double g) {
  const double nu = solid.material.poisson_ratio;
  const double e_mod =
      solid.plane == PlaneMode::strain ? solid.material.youngs_modulus / (1.0 - nu * nu) : solid.material.youngs_modulus;
  const double ei = e_mod * std::pow(plate.thickness, 3) / 12.0;
  const double q = solid.material.density * plate.thickness * g;
  return q > 0.0 ? 1.986 * std::cbrt(ei / q) : std::numeric_limits<double>::infinity();
}

}  // namespace seiche::solid
