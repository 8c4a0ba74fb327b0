#include "modes_command.h"

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "hydrostatic_load.h"
#include "scene_loader.h"
#include "solid_solvers.h"
#include "tool_script.h"
#include "seiche/core/errors.h"
#include "seiche/core/h5_file.h"
#include "seiche/core/output.h"
#include "seiche/coupler/coupled_model.h"
#include "seiche/fluid/params.h"
#include "seiche/solid/modes.h"

namespace seiche::app {

namespace {

constexpr double kPi = 3.14159265358979323846;

double parse_number(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v)) throw InputError(flag + ": '" + text + "' is not a number");
  return v;
}

int parse_int(const std::string& flag, const std::string& text, int lo, int hi) {
  const double v = parse_number(flag, text);
  if (v != std::floor(v) || v < lo || v > hi)
    throw InputError(flag + ": '" + text + "' must be an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return static_cast<int>(v);
}

// The water, plates and rigid walls of a validated scene; per rigid wall,
// `motions` gets its prescribed motion and `hydrostatic` its hydrostatic load
// rates (zero for a fixed wall).
solid::ModesScene modes_scene(const Scene& s, std::vector<coupling::RigidMotion>& motions,
                              std::vector<HydrostaticRates>& hydrostatic) {
  solid::ModesScene m;
  m.common = s.common;
  const ConfigNode& root = s.root;
  if (auto sol = root.optional_child("solid")) {
    // The linear modes are the deal.II plate's (solid_dealii/modes.h).
    if (solid_solver_name(*sol) != kDefaultSolidSolver)
      sol->fail("solver", "seiche modes knows the plates of '" + std::string(kDefaultSolidSolver) + "' only");
    m.solid = solid::read_solid_params(*sol, s.common);
  }
  const auto fl = root.optional_child("fluid");
  if (!fl) root.fail("fluid", "seiche modes needs the water: the scene has no fluid section");
  const fluid::FluidParams fp = fluid::read_fluid_params(*fl, s.common);
  m.water_density = fp.density;
  m.sound_speed = fluid::resolved_sound_speed(fp, s.common.body_force.gravity);
  for (const auto& w : fp.water) m.water.emplace_back(w.lo, w.hi);
  for (const auto& g : fp.gauges) m.gauges.emplace_back(g.name, g.point.x());
  if (auto c = root.optional_child("coupling")) {
    const auto cp = coupling::CouplingParams::read(*c, s.common.tank);
    const auto walls = c->has("rigid_walls") ? c->child("rigid_walls").elements() : std::vector<ConfigNode>{};
    for (std::size_t i = 0; i < cp.rigid_walls.size(); ++i) {
      const auto& v = cp.rigid_walls[i].vertices;
      Vec2 lo = v[0], hi = v[0];
      for (const auto& p : v) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      bool box = v.size() == 4;
      for (const auto& p : v) {
        const double tol = 1e-9 * (hi - lo).norm();
        box = box && (std::abs(p.x() - lo.x()) < tol || std::abs(p.x() - hi.x()) < tol) &&
              (std::abs(p.y() - lo.y()) < tol || std::abs(p.y() - hi.y()) < tol);
      }
      if (!box) {
        std::ostringstream os;
        os << "seiche modes takes rigid walls that are axis-aligned rectangles; this one has " << v.size()
           << " vertices from (" << lo.x() << ", " << lo.y() << ") to (" << hi.x() << ", " << hi.y() << ") m";
        walls.at(i).fail(os.str());
      }
      m.rigid.emplace_back(lo, hi);
      m.rigid_names.push_back(cp.rigid_walls[i].name);
      const auto& mo = cp.rigid_walls[i].motion;
      motions.push_back(mo);
      // The still level over the wall: the highest water box across its
      // middle (none: no water over it, no hydrostatic load).
      double level = 0.0;
      for (const auto& w : fp.water)
        if (w.lo.x() <= 0.5 * (lo.x() + hi.x()) && 0.5 * (lo.x() + hi.x()) <= w.hi.x()) level = std::max(level, w.hi.y());
      hydrostatic.push_back(mo.type == coupling::RigidMotion::Type::sine
                                ? hydrostatic_load_rate(v, mo, s.common.tank, level, fp.density,
                                                        -s.common.body_force.gravity.y())
                                : HydrostaticRates{});
    }
  }
  return m;
}

// A rigid wall's velocity field per unit rate of its motion's time function,
// U(x) = A + Theta ez x (x - P) (m), and the loads written for it: the force
// along x, and with a rotation the moment about the pivot.
solid::HydroelasticModes::RigidField rocking_about(const Vec2& p) {
  return [p](const Vec2& x) { return Vec2(-(x - p).y(), (x - p).x()); };  // ez x (x - P)
}

solid::HydroelasticModes::RigidField rigid_motion_field(const coupling::RigidMotion& mo) {
  return [mo, rock = rocking_about(mo.pivot)](const Vec2& x) { return Vec2(mo.amplitude + mo.rotation * rock(x)); };
}

std::vector<std::pair<std::string, solid::HydroelasticModes::RigidField>> rigid_outputs(
    const coupling::RigidMotion& mo) {
  std::vector<std::pair<std::string, solid::HydroelasticModes::RigidField>> out;
  out.push_back({"force_x", [](const Vec2&) { return Vec2(1.0, 0.0); }});
  if (mo.rotation != 0.0)
    out.push_back({"moment", rocking_about(mo.pivot)});
  return out;
}

std::string pad3(int k) {
  char b[16];
  std::snprintf(b, sizeof b, "%03d", k);
  return b;
}

void write_xdmf(const std::string& file, const std::string& mesh, std::size_t n_points, std::size_t n_quads,
                int n_modes, const std::vector<double>& freq,
                const std::vector<std::pair<std::string, int>>& fields) {
  std::ofstream x(file);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"" << mesh << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (int k = 0; k < n_modes; ++k) {
    x << "   <Grid Name=\"mode " << k + 1 << " (" << freq[k] << " Hz)\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << k + 1 << "\"/>\n"
      << "    <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << n_quads << "\">\n"
      << "     <DataItem Dimensions=\"" << n_quads << " 4\" NumberType=\"Int\" Format=\"HDF\">modes.h5:/mesh/"
      << mesh << "/quads</DataItem>\n    </Topology>\n"
      << "    <Geometry GeometryType=\"XY\">\n     <DataItem Dimensions=\"" << n_points
      << " 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">modes.h5:/mesh/" << mesh
      << "/points</DataItem>\n    </Geometry>\n";
    for (const auto& [name, comps] : fields) {
      x << "    <Attribute Name=\"" << name << "\" AttributeType=\"" << (comps == 1 ? "Scalar" : "Vector")
        << "\" Center=\"Node\">\n     <DataItem Dimensions=\"" << n_points;
      if (comps > 1) x << " " << comps;
      x << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">modes.h5:/shapes/" << pad3(k + 1) << "/" << name
        << "</DataItem>\n    </Attribute>\n";
    }
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
}

std::vector<double> flat(const std::vector<Vec2>& v, bool pad) {
  std::vector<double> f;
  for (const auto& p : v) {
    f.push_back(p.x());
    f.push_back(p.y());
    if (pad) f.push_back(0.0);
  }
  return f;
}

std::vector<int> flat(const std::vector<std::array<int, 4>>& q) {
  std::vector<int> f;
  for (const auto& c : q) f.insert(f.end(), c.begin(), c.end());
  return f;
}

// One column of a table written to modes.h5 and to a CSV file.
struct TableColumn {
  std::string h5_name, csv_name, unit;
  std::vector<double> values;
};

// The table's argument x and its columns: one dataset per column in
// `group`, and the same as CSV (header of csv names, one row per x).
void write_table(H5File& h5, const std::string& group, const std::string& csv_path, int precision,
                 const TableColumn& x, const std::vector<TableColumn>& cols) {
  const std::size_t n = x.values.size();
  h5.write(group + "/" + x.h5_name, x.values, n, 1, x.unit);
  for (const TableColumn& c : cols) h5.write(group + "/" + c.h5_name, c.values, n, 1, c.unit);
  std::ofstream csv(csv_path);
  csv << x.csv_name;
  for (const TableColumn& c : cols) csv << "," << c.csv_name;
  csv << "\n" << std::setprecision(precision);
  for (std::size_t i = 0; i < n; ++i) {
    csv << x.values[i];
    for (const TableColumn& c : cols) csv << "," << c.values[i];
    csv << "\n";
  }
}

// A rigid wall's harmonic load at its own frequency: incompressible and
// with the SPH water's c0, each with the pressure on the wet faces.
struct RigidHarmonic {
  std::string wall;
  double frequency, sound_speed;
  solid::HydroelasticModes::HarmonicLoad incompressible, compressible;
  HydrostaticRates hydrostatic;
};

void write_results(const ModesRequest& r, const Scene& scene, const solid::HydroelasticModes& hm,
                   const solid::FrequencyResponse* resp, const solid::ReleaseResponse* rel,
                   const solid::ReleaseResponse* forced, const std::vector<RigidHarmonic>& harmonic) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(r.output, ec);
  if (ec) throw RunError("cannot create the output folder '" + r.output + "': " + ec.message());
  const auto& modes = hm.modes();
  const auto& plates = hm.plates();
  const auto& meshes = hm.meshes();
  const std::size_t nm = modes.size(), np = plates.size();
  H5File h5(r.output + "/modes.h5");
  std::vector<double> freq, share, elev, tips;
  for (const auto& m : modes) {
    freq.push_back(m.frequency);
    share.push_back(m.plate_strain_fraction);
    elev.push_back(m.max_elevation);
    tips.insert(tips.end(), m.tip_x.begin(), m.tip_x.end());
  }
  h5.write("/modes/frequency", freq, nm, 1, "Hz");
  h5.write("/modes/plate_strain_fraction", share, nm, 1, "1");
  h5.write("/modes/max_surface_elevation", elev, nm, 1, "m");
  if (np > 0) h5.write("/modes/tip_x", tips, nm, np, "m");
  std::vector<double> added, gen, dry;
  for (const auto& p : plates) {
    added.push_back(p.added_mass);
    gen.push_back(p.generalized_mass);
    dry.push_back(p.dry_frequency);
  }
  if (np > 0) {
    h5.write("/modes/added_mass_first_dry_mode", added, np, 1, "kg/m");
    h5.write("/modes/generalized_mass_first_dry_mode", gen, np, 1, "kg/m");
    h5.write("/modes/dry_frequency", dry, np, 1, "Hz");
  }
  h5.attribute("/modes", "scene", scene.root.resolved_yaml());
  h5.attribute("/modes", "seiche_version", SEICHE_VERSION);
  h5.attribute("/modes", "git_revision", git_revision());
  h5.attribute("/modes", "surface", r.surface_potential_zero ? "phi = 0" : "free");
  h5.attribute("/modes", "scaling", "each mode scaled so that its largest tip or surface displacement is 1 mm");
  h5.write("/mesh/water/points", flat(meshes.water_vertices, false), meshes.water_vertices.size(), 2, "m");
  h5.write("/mesh/water/quads", flat(meshes.water_quads), meshes.water_quads.size(), 4);
  if (!meshes.surface_x.empty()) h5.write("/surface/x", meshes.surface_x, meshes.surface_x.size(), 1, "m");
  for (std::size_t p = 0; p < np; ++p) {
    const std::string g = "/mesh/plate_" + plates[p].name;
    h5.write(g + "/points", flat(meshes.plate_vertices[p], false), meshes.plate_vertices[p].size(), 2, "m");
    h5.write(g + "/quads", flat(meshes.plate_quads[p]), meshes.plate_quads[p].size(), 4);
  }
  for (std::size_t k = 0; k < nm; ++k) {
    const solid::ModeFields f = hm.fields(static_cast<int>(k));
    const std::string g = "/shapes/" + pad3(static_cast<int>(k) + 1);
    h5.write(g + "/pressure", f.pressure, f.pressure.size(), 1, "Pa");
    if (!f.surface_elevation.empty())
      h5.write(g + "/surface_elevation", f.surface_elevation, f.surface_elevation.size(), 1, "m");
    for (std::size_t p = 0; p < np; ++p)
      h5.write(g + "/displacement_" + plates[p].name, flat(f.plate_displacement[p], true),
               f.plate_displacement[p].size(), 3, "m");
    h5.attribute(g, "frequency_Hz", modes[k].frequency);
  }
  write_xdmf(r.output + "/modes_water.xdmf", "water", meshes.water_vertices.size(), meshes.water_quads.size(),
             static_cast<int>(nm), freq, {{"pressure", 1}});
  for (std::size_t p = 0; p < np; ++p)
    write_xdmf(r.output + "/modes_plate_" + plates[p].name + ".xdmf", "plate_" + plates[p].name,
               meshes.plate_vertices[p].size(), meshes.plate_quads[p].size(), static_cast<int>(nm), freq,
               {{"displacement_" + plates[p].name, 3}});
  if (resp) {
    std::vector<TableColumn> cols;
    for (std::size_t q = 0; q < resp->names.size(); ++q) {
      TableColumn amp{resp->names[q] + "_amplitude", resp->names[q] + "_amplitude_m_per_m_s2", "m/(m/s^2)", {}};
      TableColumn ph{resp->names[q] + "_phase", resp->names[q] + "_phase_deg", "deg", {}};
      for (const auto& v : resp->value[q]) {
        amp.values.push_back(std::abs(v));
        ph.values.push_back(std::arg(v) * 180.0 / kPi);
      }
      cols.push_back(std::move(amp));
      cols.push_back(std::move(ph));
    }
    write_table(h5, "/response", r.output + "/response.csv", 8, {"frequency", "frequency_Hz", "Hz", resp->frequency},
                cols);
    h5.attribute("/response", "sloshing_damping_ratio", r.sloshing_damping);
    h5.attribute("/response", "input", "harmonic table acceleration of unit amplitude along x; tank frame");
  }
  if (rel) {
    std::vector<TableColumn> cols;
    for (std::size_t q = 0; q < rel->names.size(); ++q)
      cols.push_back({rel->names[q], rel->names[q] + "_m", "m", rel->value[q]});
    write_table(h5, "/release", r.output + "/release.csv", 10, {"time", "time_s", "s", rel->time}, cols);
    h5.write("/release/modal_amplitude", rel->modal_amplitude, rel->modal_amplitude.size(), 1, "m");
    h5.attribute("/release", "sloshing_damping_ratio", r.sloshing_damping);
    h5.attribute("/release", "input",
                 "free vibration from the scene's released static shape, water at rest; displacements about the static state");
  }
  if (forced) {
    std::vector<TableColumn> cols;
    for (std::size_t q = 0; q < forced->names.size(); ++q) {
      const std::string& n = forced->names[q];
      // A rigid wall's loads; the rest are displacements.
      const bool force = n.rfind("force_x_", 0) == 0, moment = n.rfind("moment_", 0) == 0;
      cols.push_back({n, n + (force ? "_N_m" : moment ? "_N_m_m" : "_m"), force ? "N/m" : moment ? "N m/m" : "m",
                      forced->value[q]});
    }
    if (scene.common.body_force.excitation) {
      TableColumn acc{"table_acceleration", "table_acceleration_m_s2", "m/s^2", {}};
      for (double t : forced->time) acc.values.push_back(scene.common.body_force.excitation->acceleration(t));
      cols.push_back(std::move(acc));
    }
    write_table(h5, "/forced", r.output + "/forced.csv", 10, {"time", "time_s", "s", forced->time}, cols);
    h5.attribute("/forced", "sloshing_damping_ratio", r.sloshing_damping);
    h5.attribute("/forced", "input",
                 "the scene's table motion and each rigid wall's sine motion, from rest: plates in their static state, "
                 "water at rest; displacements about the static state, force_x_<wall> the water's force on the wall, "
                 "moment_<wall> its moment about the wall's pivot");
  }
  for (const RigidHarmonic& h : harmonic) {
    const std::string g = "/harmonic/" + h.wall;
    const std::size_t n = h.compressible.x.size();
    h5.write(g + "/x", flat(h.compressible.x, false), n, 2, "m");
    h5.write(g + "/normal", flat(h.compressible.normal, false), n, 2, "1");
    h5.write(g + "/weight", h.compressible.weight, n, 1, "m");
    h5.write(g + "/pressure", h.compressible.pressure, n, 1, "Pa");
    h5.write(g + "/pressure_incompressible", h.incompressible.pressure, n, 1, "Pa");
    h5.attribute(g, "frequency_Hz", h.frequency);
    h5.attribute(g, "sound_speed_m_s", h.sound_speed);
    h5.attribute(g, "hydrostatic_force_x_N_m", h.hydrostatic.force_x);
    h5.attribute(g, "hydrostatic_moment_N_m_m", h.hydrostatic.moment);
    h5.attribute(g, "input",
                 "the wall's sine motion s = sin(2 pi f t) at its own frequency, steady: the pressure in phase with s "
                 "at the wet faces' quadrature points (normal out of the water, weight: the load is the sum of "
                 "pressure x normal x weight), with the SPH water's c0 and incompressible; the hydrostatic_* "
                 "attributes: the still water's hydrostatic load per unit s, which --forced adds");
  }
}

void plot_modes(const std::string& dir) {
  const std::string cmd =
      "/usr/bin/python3 '" + tool_script("plot_modes.py") + "' '" + dir + "/modes.h5' --output '" + dir + "'";
  if (std::system(cmd.c_str()) != 0) throw RunError("modes: the plot failed (" + cmd + ")");
}

}  // namespace

std::vector<std::string> modes_option_names() {
  return {"--count", "--response", "--sloshing-damping", "--cell-size", "--degree",
          "--surface", "--prestress", "--release", "--forced"};
}

namespace {
// T_END:DT of --release and --forced (s).
void parse_time_grid(const std::string& flag, const std::string& value, double& end, double& dt) {
  const auto a = value.find(':');
  if (a == std::string::npos) throw InputError(flag + ": '" + value + "' must be T_END:DT (s)");
  end = parse_number(flag, value.substr(0, a));
  dt = parse_number(flag, value.substr(a + 1));
  if (end <= 0.0 || dt <= 0.0 || end / dt > 1e7)
    throw InputError(flag + ": '" + value + "' needs T_END > 0, DT > 0 and at most 1e7 samples");
}
}  // namespace

bool parse_modes_option(const std::string& flag, const std::string& value, ModesRequest& r) {
  if (flag == "--count") {
    r.count = parse_int(flag, value, 1, 1000);
  } else if (flag == "--cell-size") {
    r.cell_size = parse_number(flag, value);
    if (r.cell_size <= 0.0) throw InputError("--cell-size: '" + value + "' must be positive (m)");
  } else if (flag == "--degree") {
    r.degree = parse_int(flag, value, 1, 4);
  } else if (flag == "--surface") {
    if (value != "free" && value != "phi0") throw InputError("--surface: '" + value + "' must be free or phi0");
    r.surface_potential_zero = value == "phi0";
  } else if (flag == "--prestress") {
    if (value != "buoyant" && value != "dry" && value != "none")
      throw InputError("--prestress: '" + value + "' must be buoyant, dry or none");
    r.prestress = value;
  } else if (flag == "--sloshing-damping") {
    r.sloshing_damping = parse_number(flag, value);
    if (r.sloshing_damping < 0.0 || r.sloshing_damping >= 1.0)
      throw InputError("--sloshing-damping: '" + value + "' must be a ratio in [0, 1)");
  } else if (flag == "--response") {
    const auto a = value.find(':'), b = value.rfind(':');
    if (a == std::string::npos || a == b) throw InputError("--response: '" + value + "' must be F0:F1:N");
    r.f0 = parse_number(flag, value.substr(0, a));
    r.f1 = parse_number(flag, value.substr(a + 1, b - a - 1));
    r.n_frequencies = parse_int(flag, value.substr(b + 1), 1, 100000);
    if (r.f0 <= 0.0 || r.f1 < r.f0)
      throw InputError("--response: '" + value + "' needs 0 < F0 <= F1 (Hz)");
    r.response = true;
  } else if (flag == "--release") {
    parse_time_grid(flag, value, r.release_end, r.release_dt);
    r.release = true;
  } else if (flag == "--forced") {
    parse_time_grid(flag, value, r.forced_end, r.forced_dt);
    r.forced = true;
  } else {
    return false;
  }
  return true;
}

int run_modes(const ModesRequest& r) {
  const Scene scene = load_scene(r.scene, r.overrides);
  std::vector<coupling::RigidMotion> motions;
  std::vector<HydrostaticRates> hydrostatic;
  const solid::ModesScene ms = modes_scene(scene, motions, hydrostatic);
  solid::ModesOptions o;
  o.count = r.count;
  o.cell_size = r.cell_size;
  o.degree = r.degree;
  o.surface_potential_zero = r.surface_potential_zero;
  o.prestress = r.prestress == "dry"    ? solid::ModesOptions::Prestress::dry
                : r.prestress == "none" ? solid::ModesOptions::Prestress::none
                                        : solid::ModesOptions::Prestress::buoyant;
  if (r.response && r.surface_potential_zero)
    throw InputError("--response needs the free surface (--surface free)");
  if (r.release && r.surface_potential_zero) throw InputError("--release needs the free surface (--surface free)");
  if (r.forced && r.surface_potential_zero) throw InputError("--forced needs the free surface (--surface free)");
  const solid::HydroelasticModes hm(ms, o);
  const auto& z = hm.sizes();
  std::cout << "# seiche modes: scene '" << scene.common.name << "', linear potential flow ("
            << (r.surface_potential_zero ? "phi = 0 on the still surface" : "free surface") << "; plates prestressed by "
            << (r.prestress == "none" ? "nothing" : r.prestress == "dry" ? "their dry weight" : "their buoyant weight")
            << ")\n";
  std::cout << "water: " << z.water_cells << " cells (edges " << z.min_cell * 1e3 << " to " << z.max_cell * 1e3
            << " mm), " << z.water_dofs << " potential dofs (Q" << r.degree << "), " << z.surface_dofs
            << " on the free surface; plates: " << z.plate_dofs << " dofs; unknowns after the volume constraints: "
            << z.unknowns << "\n";
  for (const auto& p : hm.plates())
    std::cout << "plate '" << p.name << "': dry " << std::setprecision(4) << p.dry_frequency
              << " Hz (the plate alone, as seiche check); first dry mode with unit tip displacement: generalised mass "
              << p.generalized_mass << " kg/m, added mass " << p.added_mass << " kg/m (phi = 0 on the surface), ratio "
              << p.added_mass / p.generalized_mass << "\n";
  std::cout << "\n mode   f (Hz)    T (s)  strain share  kind      ";
  for (const auto& p : hm.plates()) std::cout << std::setw(12) << ("tip " + p.name) << " ";
  std::cout << "max surface\n";
  int k = 0;
  for (const auto& m : hm.modes()) {
    std::cout << std::setw(5) << ++k << std::fixed << std::setprecision(4) << std::setw(9) << m.frequency
              << std::setw(9) << 1.0 / m.frequency << std::setprecision(3) << std::setw(14) << m.plate_strain_fraction
              << "  " << std::left << std::setw(10) << (m.plate_dominated() ? "plate" : "sloshing") << std::right;
    for (double t : m.tip_x) std::cout << std::setw(10) << t * 1e3 << " mm ";
    std::cout << std::setw(8) << m.max_elevation * 1e3 << " mm\n";
    std::cout.unsetf(std::ios::fixed);
  }
  std::cout << "(each mode scaled so that its largest tip or surface displacement is 1 mm)\n";
  std::vector<RigidHarmonic> harmonic;
  for (std::size_t w = 0; w < ms.rigid.size(); ++w) {
    const coupling::RigidMotion& mo = motions[w];
    if (mo.type != coupling::RigidMotion::Type::sine || r.surface_potential_zero) continue;
    const int k = static_cast<int>(hm.plates().size() + w);
    const double w2 = std::pow(2.0 * kPi * mo.frequency, 2);
    const auto motion = rigid_motion_field(mo);
    std::vector<solid::HydroelasticModes::RigidField> fields;
    std::vector<std::string> names;
    for (const auto& [name, field] : rigid_outputs(mo)) names.push_back(name), fields.push_back(field);
    harmonic.push_back({ms.rigid_names[w], mo.frequency, ms.sound_speed,
                        hm.rigid_harmonic_load(k, motion, fields, mo.frequency),
                        hm.rigid_harmonic_load(k, motion, fields, mo.frequency, ms.sound_speed), hydrostatic[w]});
    const RigidHarmonic& h = harmonic.back();
    const auto precision = std::cout.precision(5);
    std::cout << "rigid wall '" << ms.rigid_names[w] << "' moving as s = sin(2 pi " << mo.frequency
              << " t): the linear water load in phase with s, incompressible; with the SPH water's compressibility (c0 = "
              << ms.sound_speed << " m/s)\n";
    for (std::size_t o = 0; o < names.size(); ++o) {
      const double fi = h.incompressible.load[o], fc = h.compressible.load[o];
      const bool moment = names[o] == "moment";
      const double per = moment ? mo.rotation : mo.amplitude.x();  // the load's own coordinate's amplitude
      std::cout << "  " << (moment ? "moment about the pivot " : "force along x ") << fi << " / " << fc
                << (moment ? " N m/m" : " N/m");
      if (per != 0.0 && (moment ? mo.amplitude.squaredNorm() == 0.0 : mo.rotation == 0.0 && mo.amplitude.y() == 0.0))
        std::cout << (moment ? ", added moment of inertia " : ", added mass ") << fi / (per * w2) << " / "
                  << fc / (per * w2) << (moment ? " kg m^2/m" : " kg/m");
      std::cout << "\n";
    }
    std::cout << "  hydrostatic, the still water's pressure on the moved wall (in --forced, not above): force along x "
              << hydrostatic[w].force_x << " N/m";
    if (mo.rotation != 0.0) std::cout << ", moment " << hydrostatic[w].moment << " N m/m";
    std::cout << "\n";
    std::cout.precision(precision);
  }
  std::unique_ptr<solid::FrequencyResponse> resp;
  if (r.response)
    resp = std::make_unique<solid::FrequencyResponse>(hm.response(r.f0, r.f1, r.n_frequencies, r.sloshing_damping));
  std::unique_ptr<solid::ReleaseResponse> rel;
  if (r.release)
    rel = std::make_unique<solid::ReleaseResponse>(hm.release(r.release_end, r.release_dt, r.sloshing_damping));
  std::unique_ptr<solid::ReleaseResponse> forced;
  if (r.forced) {
    // The table's motion drives the plates and gauges; each rigid wall's
    // own sine motion gives its force history (from rest, as the run).
    forced = std::make_unique<solid::ReleaseResponse>();
    if (scene.common.body_force.excitation) {
      *forced = hm.forced(r.forced_end, r.forced_dt, r.sloshing_damping);
    }
    for (std::size_t w = 0; w < ms.rigid.size(); ++w) {
      const coupling::RigidMotion& mo = motions[w];
      if (mo.type != coupling::RigidMotion::Type::sine) continue;
      std::vector<std::pair<std::string, solid::HydroelasticModes::RigidField>> outputs;
      for (const auto& [name, field] : rigid_outputs(mo)) outputs.push_back({name + "_" + ms.rigid_names[w], field});
      solid::ReleaseResponse f =
          hm.rigid_sine_forced(static_cast<int>(hm.plates().size() + w), rigid_motion_field(mo), outputs,
                               mo.frequency, mo.phase, r.forced_end, r.forced_dt, r.sloshing_damping);
      // The still water's hydrostatic load on the moved wall, which the run's load holds.
      for (std::size_t o = 0; o < f.names.size(); ++o) {
        const double rate = f.names[o].rfind("moment_", 0) == 0 ? hydrostatic[w].moment : hydrostatic[w].force_x;
        for (std::size_t i = 0; i < f.time.size(); ++i) f.value[o][i] += rate * mo.s(f.time[i]);
      }
      forced->time = f.time;
      forced->names.insert(forced->names.end(), f.names.begin(), f.names.end());
      forced->value.insert(forced->value.end(), f.value.begin(), f.value.end());
    }
    if (forced->names.empty())
      throw InputError("--forced needs a table excitation or a rigid wall moving as a sine");
  }
  std::cout << std::setprecision(3) << "time: mesh and plates " << z.seconds_mesh << " s, added mass "
            << z.seconds_added_mass << " s, eigenproblem " << z.seconds_eigen << " s\n";
  if (resp) {
    std::cout << "\nresponse per unit table acceleration (m per m/s^2), peak of each:\n";
    for (std::size_t q = 0; q < resp->names.size(); ++q) {
      std::size_t best = 0;
      for (std::size_t i = 0; i < resp->frequency.size(); ++i)
        if (std::abs(resp->value[q][i]) > std::abs(resp->value[q][best])) best = i;
      std::cout << "  " << resp->names[q] << ": " << std::abs(resp->value[q][best]) << " at "
                << resp->frequency[best] << " Hz\n";
    }
  }
  if (rel && !rel->names.empty()) {
    std::cout << "\nrelease: " << rel->names[0] << " carried by the lowest modes (m):";
    const std::size_t shown = std::min<std::size_t>(rel->modal_amplitude.size(), hm.modes().size());
    for (std::size_t k = 0; k < shown; ++k)
      std::cout << " " << k + 1 << ": " << std::setprecision(4) << rel->modal_amplitude[k];
    std::cout << "\n";
  }
  if (!r.output.empty()) {
    write_results(r, scene, hm, resp.get(), rel.get(), forced.get(), harmonic);
    plot_modes(r.output);
    std::cout << "wrote " << r.output << "/modes.h5, modes.png" << (resp ? ", response.csv, response.png" : "")
              << (rel ? ", release.csv" : "") << (forced ? ", forced.csv" : "") << "\n";
  }
  return 0;
}

}  // namespace seiche::app
