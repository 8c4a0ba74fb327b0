// fluid.structure_boundary: ghost, the default.
//
// Each structure's outline is cut into faces (chains of edges between
// corners, where the outline turns by more than 30 degrees). Behind every
// face sit fixed ghost particles in layers half a spacing apart, moving with
// its edges: ghost k of a face hangs at arclength (k + 1/2) ds along it, layer
// l at depth (l + 1/2) dx behind the edge there, and stands for ds x dx of
// structure. A particle sees a ghost if its line of sight enters the
// structure through the ghost's face first, so at a convex corner the water
// diagonally off the corner sees the ghosts of both faces, each where it
// looks through that face, and the corner is filled once; beside a thin plate
// the layers reach past its far face, and only the near side's water sees
// them. The ghost's pressure is extrapolated from the water that sees it,
// P_g = sum_f (P_f + rho_f (b - a_g) . (x_g - x_f)) W_gf / sum_f W_gf, a_g
// the structure's acceleration at the ghost (Adami, Hu & Adams 2012,
// J. Comput. Phys. 231), its density follows from the equation of state, its velocity
// is the water's (extrapolated the same way) with the normal part relative to
// the edge reversed (free slip, Marrone et al. 2011), and the full pair
// force on it, equal and opposite, is the structure's load at the ghost's foot.
//
// Fluid pairs: a segment that crosses two faces meeting at a vertex goes
// round a corner and is allowed (the ghosts fill only the structure, so a
// particle above a plate's top face needs the water beside the plate below
// the corner); one that crosses opposite faces of a plate, or a single face,
// is barred.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "seiche/core/geometry.h"
#include "seiche/fluid/structure_boundary.h"

namespace seiche::fluid {

namespace {

class GhostBoundary final : public StructureBoundary {
 public:
  explicit GhostBoundary(double dx) : dx_(dx) {}
  bool seeds_ghosts() const override { return true; }

  void set_edges(const FluidContext& fluid, const StructureEdges& edges) override {
    // The faces and ghost sites of the outlines, built once (the coupler
    // passes the same edges in the same order every step).
    if (faces_for_walls_ != edges.walls.size()) build_faces(fluid, edges);
    place_ghosts(edges);
    // Each copy's face and outward normal (mirrored with it).
    copy_face_.resize(edges.copies.size());
    copy_normal_.resize(edges.copies.size());
    for (std::size_t c = 0; c < edges.copies.size(); ++c) {
      const int q = edges.copy_of[c];
      copy_face_[c] = wall_face_[q];
      copy_normal_[c] = Vec2(edges.copy_sign[c].x() * edges.normal[q].x(), edges.copy_sign[c].y() * edges.normal[q].y());
    }
  }

  void add_seeds(const FluidContext& fluid, const StructureEdges&, const ParticleView&,
                 std::vector<NeighbourSeed>& seeds) const override {
    for (std::size_t g = 0; g < sites_.size(); ++g) {
      if (!fluid.tank.contains(ghost_x_[g])) continue;
      const GhostSite& site = sites_[g];
      seeds.push_back({ghost_x_[g], ghost_v_[g], fluid.params.density, -1, site.wall, site.eta, EntryKind::ghost,
                       site.volume, ghost_a_[g]});
    }
  }

  void after_pack(const FluidContext& fluid, const StructureEdges& edges, PackedEntries& packed,
                  const std::vector<Vec2>& acc, const Vec2& body) override {
    packed_ghosts_.clear();
    for (std::size_t k = 0; k < packed.kind.size(); ++k)
      if (packed.kind[k] >= EntryKind::ghost) packed_ghosts_.push_back(static_cast<int>(k));
    extrapolate_pressures(fluid, edges, packed, acc, body);
  }

  bool pair_barred(const StructureEdges& edges, double xi, double yi, double xj, double yj, int cell) const override;

  bool sees(const StructureEdges& edges, const PackedEntries& packed, const std::vector<Vec2>&, double xi, double yi,
            int cell, int k) const override {
    return visible(edges, xi, yi, packed.x[k], packed.y[k], wall_face_[packed.wall[k]], cell);
  }

  std::size_t n_sites() const override { return sites_.size(); }

  std::string describe() const override {
    if (face_adjacent_.empty()) return "ghost particles";
    return "ghost particles (" + std::to_string(sites_.size()) + " sites; " + std::to_string(face_adjacent_.size()) +
           " faces)";
  }

 private:
  void build_faces(const FluidContext& fluid, const StructureEdges& edges);  // faces, adjacency, sites
  void place_ghosts(const StructureEdges& edges);  // ghost positions and velocities from the current walls
  /// Whether the particle at (xi, yi) sees face `face`'s ghost at (xg, yg):
  /// its line of sight enters the structure through that face first.
  bool visible(const StructureEdges& edges, double xi, double yi, double xg, double yg, int face, int cell) const;
  void extrapolate_pressures(const FluidContext& fluid, const StructureEdges& edges, PackedEntries& packed,
                             const std::vector<Vec2>& acc, const Vec2& body) const;

  // Each wall's face (a chain of edges between corners), each copy's (its
  // source's) and outward normal (mirrored with it), the faces meeting each
  // face at its ends, and the ghost sites in layers behind the faces.
  std::vector<int> wall_face_, copy_face_;
  std::vector<Vec2> copy_normal_;
  std::vector<std::array<int, 2>> face_adjacent_;
  struct GhostSite {
    int wall;       // edge it hangs from
    double eta;     // foot on the edge (0..1)
    double depth;   // behind the edge (m)
    double volume;  // area it stands for (m^2 per m)
  };
  std::vector<GhostSite> sites_;
  std::vector<Vec2> ghost_x_, ghost_v_, ghost_a_;
  std::size_t faces_for_walls_ = 0;  // walls.size() the faces were built for
  std::vector<int> packed_ghosts_;    // packed indices of ghost entries
  double dx_;                         // the particle spacing (m)
};

void GhostBoundary::build_faces(const FluidContext& fluid, const StructureEdges& edges) {
  const std::vector<seiche::coupling::Barrier>& walls = edges.walls;
  const Tank& tank = fluid.tank;
  const std::size_t nw = walls.size();
  faces_for_walls_ = nw;
  wall_face_.assign(nw, -1);
  face_adjacent_.clear();
  sites_.clear();
  if (nw == 0) return;
  const double dx = fluid.params.dx;
  // The edge of the same structure that starts where this one ends.
  std::vector<int> next(nw, -1), prev(nw, -1);
  for (std::size_t w = 0; w < nw; ++w) {
    double best = 1e-3 * dx;
    for (std::size_t v = 0; v < nw; ++v) {
      if (v == w || walls[v].structure != walls[w].structure) continue;
      const double d = (walls[v].a - walls[w].b).norm();
      if (d <= best) best = d, next[w] = static_cast<int>(v);
    }
    if (next[w] >= 0) prev[next[w]] = static_cast<int>(w);
  }
  auto direction = [&](std::size_t w) {
    const Vec2 e = walls[w].b - walls[w].a;
    const double len = e.norm();
    return len > 0.0 ? Vec2(e / len) : Vec2(Vec2::Zero());
  };
  const double cos_corner = std::cos(30.0 * M_PI / 180.0);
  std::vector<char> corner_after(nw, 0);
  for (std::size_t w = 0; w < nw; ++w)
    corner_after[w] = next[w] < 0 || direction(w).dot(direction(static_cast<std::size_t>(next[w]))) < cos_corner;
  std::vector<std::vector<int>> faces;
  auto walk = [&](int w0, bool stop_at_corners) {
    const int f = static_cast<int>(faces.size());
    faces.emplace_back();
    int v = w0;
    while (v >= 0 && wall_face_[v] < 0) {
      wall_face_[v] = f;
      faces.back().push_back(v);
      if (stop_at_corners && corner_after[v]) break;
      v = next[v];
    }
  };
  for (std::size_t w = 0; w < nw; ++w)
    if (wall_face_[w] < 0 && (prev[w] < 0 || corner_after[prev[w]])) walk(static_cast<int>(w), true);
  for (std::size_t w = 0; w < nw; ++w)  // outlines without corners: one face each
    if (wall_face_[w] < 0) walk(static_cast<int>(w), false);
  face_adjacent_.assign(faces.size(), {-1, -1});
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const int first = faces[f].front(), last = faces[f].back();
    if (prev[first] >= 0) face_adjacent_[f][0] = wall_face_[prev[first]];
    if (next[last] >= 0) face_adjacent_[f][1] = wall_face_[next[last]];
  }

  // Ghost sites. A face lying on a tank wall (a plate's clamped base on the
  // floor) faces no water and gets none.
  const int n_layers = static_cast<int>(std::ceil(fluid.kernel.support() / dx - 1e-9));
  const double tol = 1e-3 * dx;
  for (const auto& face : faces) {
    unsigned on_wall = 15u;  // the tank walls every vertex of the face lies on
    double length = 0.0;
    for (int w : face) {
      on_wall &= tank.walls_at(walls[w].a, tol) & tank.walls_at(walls[w].b, tol);
      length += (walls[w].b - walls[w].a).norm();
    }
    if (on_wall != 0u || length <= 0.0) continue;
    const int n = std::max(1, static_cast<int>(std::lround(length / dx)));
    const double ds = length / n;
    std::size_t e = 0;
    double start = 0.0;  // arclength at the start of face[e]
    for (int k = 0; k < n; ++k) {
      const double s = (k + 0.5) * ds;
      double len = (walls[face[e]].b - walls[face[e]].a).norm();
      while (s > start + len && e + 1 < face.size()) {
        start += len;
        ++e;
        len = (walls[face[e]].b - walls[face[e]].a).norm();
      }
      const double eta = len > 0.0 ? std::clamp((s - start) / len, 0.0, 1.0) : 0.5;
      for (int l = 0; l < n_layers; ++l) sites_.push_back({face[e], eta, (l + 0.5) * dx, ds * dx});
    }
  }
}

void GhostBoundary::place_ghosts(const StructureEdges& edges) {
  ghost_x_.resize(sites_.size());
  ghost_v_.resize(sites_.size());
  ghost_a_.resize(sites_.size());
  for (std::size_t g = 0; g < sites_.size(); ++g) {
    const GhostSite& site = sites_[g];
    const auto& bar = edges.walls[site.wall];
    ghost_x_[g] = bar.a + site.eta * (bar.b - bar.a) - site.depth * edges.normal[site.wall];
    ghost_v_[g] = (1.0 - site.eta) * bar.va + site.eta * bar.vb;
    ghost_a_[g] = (1.0 - site.eta) * bar.aa + site.eta * bar.ab;
  }
}

// A particle the contact has just put back onto a face sits on it, or a
// round-off inside (the final plate solve moves a face by nanometres): within
// kOnFace dx of a face it counts as outside, so it keeps its partners and
// ghosts. Without this it saw neither (every pair crossed one face) and its
// density drifted: 843 kg/m^3 on the paper plate's face at dx = 1.5 mm.
constexpr double kOnFace = 1e-3;

bool GhostBoundary::pair_barred(const StructureEdges& edges, double xi, double yi, double xj, double yj,
                                int cell) const {
  // The faces the segment crosses, and those an end lies on (a particle the
  // contact has put back onto a face, or a round-off either side of it). An
  // end on a face counts as a crossing of that face if the segment leaves
  // the end into the structure through it (through every face the end lies
  // on, at a vertex), and not at all if it leaves into the water or along
  // the face. So a particle on a face beside a corner keeps its pair round
  // the corner to the water over the adjacent face, as one a round-off off
  // the face does, and two particles on opposite faces of a plate do not
  // pair through it. (When the face an end lay on was dropped, the pair
  // round the corner crossed one face and was barred, while the ghosts
  // behind the corner are not seen through the first face: a hole in the
  // kernel that pulled the particle into the face at about 2 g, where the
  // contact put it back every step and it slid along the face.)
  int faces[4], touched[2][4];
  int n = 0, n_touched[2] = {0, 0};
  bool into[2] = {true, true};
  auto add = [&](int f) {  // false: more faces than a pair round one corner can cross
    if (std::find(faces, faces + n, f) != faces + n) return true;
    if (n == 4) return false;
    faces[n++] = f;
    return true;
  };
  const double dx = xj - xi, dy = yj - yi;
  const double len = std::sqrt(dx * dx + dy * dy);
  const double t_end = len > 0.0 ? kOnFace * dx_ / len : 0.0;
  for (int q = edges.block_start[cell]; q < edges.block_start[cell + 1]; ++q) {
    const int b = edges.block_list[q];
    const double t = segment_crossing(xi, yi, xj, yj, edges.copies[b].a, edges.copies[b].b);
    if (t < 0.0) continue;  // not crossed
    const int f = copy_face_[b];
    if (t < t_end || t > 1.0 - t_end) {  // an end on the face
      const int e = t < t_end ? 0 : 1;
      const Vec2& nrm = copy_normal_[b];
      const double out = (e == 0 ? 1.0 : -1.0) * (dx * nrm.x() + dy * nrm.y());  // < 0: into the structure
      if (!(out < 0.0)) into[e] = false;
      else if (n_touched[e] < 4 && std::find(touched[e], touched[e] + n_touched[e], f) == touched[e] + n_touched[e])
        touched[e][n_touched[e]++] = f;
      continue;
    }
    if (!add(f)) return true;
  }
  for (int e = 0; e < 2; ++e)
    if (into[e])
      for (int a = 0; a < n_touched[e]; ++a)
        if (!add(touched[e][a])) return true;
  if (n == 0) return false;
  if (n == 1) return true;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (face_adjacent_[faces[a]][0] != faces[b] && face_adjacent_[faces[a]][1] != faces[b]) return true;
  return false;
}

bool GhostBoundary::visible(const StructureEdges& edges, double xi, double yi, double xg, double yg, int face,
                            int cell) const {
  // Visible if the first crossing (ties within round-off) is through `face`:
  // the face's nearest crossing t_face, then no other edge crossed more than
  // 1e-12 before it. (The same as t_face <= min over all crossings + 1e-12:
  // adding the tie and rounding keep the order. The face's edges first, so
  // a ghost whose face the line misses, or an edge crossed first, ends the
  // test early.)
  const double len = std::sqrt((xg - xi) * (xg - xi) + (yg - yi) * (yg - yi));
  const double t_min = len > 0.0 ? -kOnFace * dx_ / len : 0.0;  // the particle on the face sees it
  const int q0 = edges.block_start[cell], q1 = edges.block_start[cell + 1];
  double t_face = 2.0;
  for (int q = q0; q < q1; ++q) {
    const int b = edges.block_list[q];
    if (copy_face_[b] != face) continue;
    const double t = segment_crossing(xi, yi, xg, yg, edges.copies[b].a, edges.copies[b].b, t_min);
    if (t >= 0.0) t_face = std::min(t_face, t);
  }
  if (!(t_face <= 1.0)) return false;
  for (int q = q0; q < q1; ++q) {
    const int b = edges.block_list[q];
    if (copy_face_[b] == face) continue;
    const double t = segment_crossing(xi, yi, xg, yg, edges.copies[b].a, edges.copies[b].b, t_min);
    if (t >= 0.0 && !(t_face <= t + 1e-12)) return false;
  }
  return true;
}

void GhostBoundary::extrapolate_pressures(const FluidContext& fluid, const StructureEdges& edges,
                                          PackedEntries& packed, const std::vector<Vec2>& acc, const Vec2& b) const {
  const Kernel2D& kernel = fluid.kernel;
  const TaitEos& eos = fluid.eos;
  const CellGrid& grid = fluid.grid;
  const double sup2 = kernel.support() * kernel.support();
  const double p_floor = -0.5 * eos.stiffness();
  const std::vector<int>& order = grid.order();
  const std::vector<int>& cell_of = grid.cell_index();
  const int nx = grid.nx();
  const bool no_slip = fluid.params.walls == FluidParams::Walls::no_slip;
  const long n_ghosts = static_cast<long>(packed_ghosts_.size());
#pragma omp parallel for num_threads(fluid.n_threads) schedule(static)
  for (long q = 0; q < n_ghosts; ++q) {
    const int k = packed_ghosts_[q];
    const int cell = cell_of[order[k]];
    const double xg = packed.x[k], yg = packed.y[k];
    const int face = wall_face_[packed.wall[k]];
    // Adami et al. 2012: P_g = sum_j (P_j + rho_j (b - a_g) . (x_g - x_j)) W_gj / sum_j W_gj,
    // a_g the structure's acceleration at the ghost.
    const Vec2& ag = acc[order[k]];
    const double gx = b.x() - ag.x(), gy = b.y() - ag.y();
    double num = 0.0, den = 0.0, vx = 0.0, vy = 0.0;
    grid.for_each_in_block(cell % nx, cell / nx, [&](int j) {
      if (!packed.real[j]) return;
      const double dx = xg - packed.x[j], dy = yg - packed.y[j];
      const double r2 = dx * dx + dy * dy;
      if (r2 >= sup2) return;
      if (!visible(edges, packed.x[j], packed.y[j], xg, yg, face, cell)) return;
      const double w = kernel.value(std::sqrt(r2));
      const double rho_j = packed.rho[j];
      num += (packed.prho2[j] * rho_j * rho_j + rho_j * (gx * dx + gy * dy)) * w;  // P_j + rho_j (b - a_g) . r
      den += w;
      vx += packed.vx[j] * w;
      vy += packed.vy[j] * w;
    });
    if (den > 0.0 && packed.kind[k] == EntryKind::ghost) {
      // Free slip (Marrone et al. 2011): the water's velocity extrapolated to
      // the ghost, its normal part relative to the wall reversed, as for a
      // mirror image. The tangential part keeps the artificial viscosity from
      // acting as a wall friction; the reversed normal part makes a particle
      // approaching the face compress against the ghosts as against its own
      // image (with the wall's normal velocity instead, about 8 times as many
      // particles reached the plate and went to the invader block in C1 at 3 mm).
      const Vec2& n = edges.normal[packed.wall[k]];
      const Vec2 vw(packed.vx[k], packed.vy[k]);
      const Vec2 vf(vx / den, vy / den);
      // No slip (fluid.walls: no_slip): the whole relative velocity reversed,
      // v_g = 2 v_w - v_f (Adami et al. 2012).
      const Vec2 vg = no_slip ? Vec2(2.0 * vw - vf) : Vec2(vf - 2.0 * (vf - vw).dot(n) * n);
      packed.vx[k] = vg.x();
      packed.vy[k] = vg.y();
    }
    const double p = den > 0.0 ? std::max(num / den, p_floor) : 0.0;
    const double rho = eos.density(p);
    packed.rho[k] = rho;
    packed.m[k] *= rho;  // held the ghost's volume
    packed.prho2[k] = eos.pressure(rho) / (rho * rho);
    packed.c[k] = eos.sound_speed(rho);
  }
}

}  // namespace

std::unique_ptr<StructureBoundary> make_ghost_boundary(const FluidParams& params) {
  return std::make_unique<GhostBoundary>(params.dx);
}

}  // namespace seiche::fluid
