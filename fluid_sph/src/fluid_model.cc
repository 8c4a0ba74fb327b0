// WCSPH solver: particle generation, neighbour search with mirror particles,
// the force pass, kick-drift-kick stepping and the run-time checks.
#include "seiche/fluid/fluid_model.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "seiche/core/errors.h"
#include "seiche/core/geometry.h"
#include "seiche/core/shares.h"
#include "tank_images.h"

namespace seiche::fluid {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string format_point(const Vec2& p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p.x() << ", " << p.y() << ") m";
  return s.str();
}

}  // namespace

double StepLimits::min() const { return std::min(cfl, std::min(force, viscous)); }

FluidModel::FluidModel(const FluidParams& params, const SceneCommon& common,
                       const std::vector<std::vector<Vec2>>& structures)
    : params_(params), tank_(common.tank), body_(common.body_force), dt_safety_(common.dt_safety),
      fixed_dt_(common.dt) {
  const double h = params_.smoothing_ratio * params_.dx;
  kernel_ = Kernel2D(h, params_.kernel);
  const double c0 = resolved_sound_speed(params_, body_.gravity);
  eos_ = TaitEos(params_.density, c0, params_.gamma);
  n_threads_ = params_.threads > 0 ? params_.threads : omp_get_max_threads();
  const StructureBoundaryEntry* model = find_structure_boundary(params_.structure_boundary);
  SEICHE_CHECK(model, "fluid: no structure_boundary model named " + params_.structure_boundary);
  boundary_ = model->make(params_);

  // Cells of h (half the support) searched in 5 x 5 blocks, on the tank
  // widened by the support so that mirror particles (at most 2h outside a
  // wall) are binned too. Against cells of 2h in 3 x 3 blocks a particle has
  // 44 candidates instead of 64 for its 22 partners (docs/fluid.md, Speed).
  const double sup = kernel_.support();
  grid_ = CellGrid(Vec2(-sup, -sup), Vec2(tank_.length + sup, tank_.height + sup), 0.5 * sup, 2);

  generate_particles(structures);
  rho_eval_ = rho_;
  vel_eval_ = vel_;
  compute_rates(0.0);
}

// Settling (fluid.settle_time) needs the structures' boundaries, which a
// coupler sets after building the water, so it waits for start() (or, for a
// caller that steps without it, the first begin_step).
void FluidModel::start() {
  if (!settled_ && params_.settle_time > 0.0 && n_steps_ == 0 && !in_step_) settle();
}

namespace {

// The outline as an axis-aligned rectangle, if it is one within tol (a plate
// standing upright; its settled outline deviates from the box by ~1e-7 m).
bool as_axis_aligned_box(const std::vector<Vec2>& poly, double tol, Vec2& lo, Vec2& hi) {
  if (poly.size() < 4) return false;
  lo = hi = poly[0];
  for (const Vec2& q : poly) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  for (const Vec2& q : poly) {
    const bool on_side = std::abs(q.x() - lo.x()) < tol || std::abs(q.x() - hi.x()) < tol ||
                         std::abs(q.y() - lo.y()) < tol || std::abs(q.y() - hi.y()) < tol;
    if (!on_side) return false;
  }
  const Vec2 size = hi - lo;  // a box has the area of its bounding box
  return std::abs(std::abs(polygon_signed_area(poly)) - size.x() * size.y()) < tol * 2.0 * (size.x() + size.y());
}

// [lo, hi] cut at the interior points of `cuts` (sorted, duplicates within tol merged).
std::vector<std::pair<double, double>> split_interval(double lo, double hi, std::vector<double> cuts, double tol) {
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::pair<double, double>> out;
  double a = lo;
  for (double c : cuts) {
    if (c <= a + tol || c >= hi - tol) continue;
    out.push_back({a, c});
    a = c;
  }
  out.push_back({a, hi});
  return out;
}

}  // namespace

void FluidModel::generate_particles(const std::vector<std::vector<Vec2>>& structures) {
  const double dx = params_.dx;
  const double g = std::max(0.0, -body_.gravity.y());
  // Structures that are axis-aligned rectangles (upright plates) get the
  // lattice fitted to their faces: the water is cut into vertical strips at
  // their vertical faces and into layers at their horizontal faces, the
  // same layers in every strip, so the rows run straight across the box and
  // meet beside a plate's top as they do in open water; in a strip a
  // structure spans, the layers it covers stay empty. Each piece has a whole
  // number of cells of about dx. So every face has its first particles dx/2
  // away, as a tank wall has, instead of a gap of up to one dx that the water
  // falls into at the start. A face closer than 1.5 dx to the box's top or
  // bottom or to another cut cuts only the strip it bounds: a common layer
  // that thin would hold one row of a spacing far from dx across the whole
  // box (a sliver thinner than dx/2 stays empty, in that strip only).
  const double tol = 1e-3 * dx;
  std::vector<std::pair<Vec2, Vec2>> boxes;
  for (const auto& poly : structures) {
    Vec2 lo, hi;
    if (as_axis_aligned_box(poly, tol, lo, hi)) boxes.push_back({lo, hi});
  }
  for (const WaterBox& box : params_.water) {
    const Vec2 size = box.hi - box.lo;
    const std::size_t n_before = pos_.size();
    std::vector<double> x_cuts;
    std::vector<double> y_cuts;
    for (const auto& b : boxes) {
      x_cuts.insert(x_cuts.end(), {b.first.x(), b.second.x()});
      if (b.second.x() <= box.lo.x() + tol || b.first.x() >= box.hi.x() - tol) continue;
      y_cuts.insert(y_cuts.end(), {b.first.y(), b.second.y()});
    }
    std::sort(y_cuts.begin(), y_cuts.end());
    std::vector<double> layer_cuts;
    for (double c : y_cuts) {
      const double below = layer_cuts.empty() ? box.lo.y() : layer_cuts.back();
      if (c - below >= 1.5 * dx && box.hi.y() - c >= 1.5 * dx) layer_cuts.push_back(c);
    }
    const auto layers = split_interval(box.lo.y(), box.hi.y(), layer_cuts, tol);
    auto cells = [dx](double a, double b) { return std::max(1, static_cast<int>(std::lround((b - a) / dx))); };
    long rows_in_layers = 0;
    for (const auto& [y0, y1] : layers) rows_in_layers += cells(y0, y1);
    long plain = 0;  // the sites of the fitted lattice without the structures
    for (const auto& [x0, x1] : split_interval(box.lo.x(), box.hi.x(), x_cuts, tol)) {
      // The strip's rows: the box's layers less what structures spanning the strip cover.
      std::vector<std::pair<double, double>> rows = layers;
      for (const auto& b : boxes) {
        if (b.first.x() > x0 + tol || b.second.x() < x1 - tol) continue;
        std::vector<std::pair<double, double>> left;
        for (const auto& [y0, y1] : rows) {
          if (b.second.y() <= y0 + tol || b.first.y() >= y1 - tol) {
            left.push_back({y0, y1});
            continue;
          }
          if (b.first.y() > y0 + tol) left.push_back({y0, b.first.y()});
          if (b.second.y() < y1 - tol) left.push_back({b.second.y(), y1});
        }
        rows.swap(left);
      }
      // Whole number of lattice cells per piece: the spacing is adjusted by
      // less than half a cell so the piece is filled exactly. A sliver
      // thinner than dx/2 (a plate next to a tank wall, a top just under the
      // surface) stays empty rather than hold squeezed particles.
      if (x1 - x0 < 0.5 * dx) continue;
      const int nx = cells(x0, x1);
      const double sx = (x1 - x0) / nx;
      plain += nx * rows_in_layers;
      for (const auto& [y0, y1] : rows) {
        if (y1 - y0 < 0.5 * dx) continue;
        const int ny = cells(y0, y1);
        const double sy = (y1 - y0) / ny;
        for (int j = 0; j < ny; ++j) {
          for (int i = 0; i < nx; ++i) {
            const double x = x0 + (i + 0.5) * sx;
            double y = y0 + (j + 0.5) * sy;
            double top = box.hi.y();
            double stretch = 1.0;
            if (params_.perturbation_mode > 0) {
              // First-order sloshing mode n: surface eta(x) = A cos(n pi x / L);
              // the column above the box floor is stretched uniformly.
              const double eta = params_.perturbation_amplitude *
                                 std::cos(params_.perturbation_mode * M_PI * x / tank_.length);
              stretch = (size.y() + eta) / size.y();
              y = box.lo.y() + (y - box.lo.y()) * stretch;
              top = box.lo.y() + size.y() * stretch;
            }
            add_site(Vec2(x, y), top, sx, sy * stretch, structures, g);
          }
        }
      }
    }
    // Left out: the sites of the box's fitted lattice the structures took.
    const long made = static_cast<long>(pos_.size() - n_before);
    if (plain > made) n_excluded_sites_ += static_cast<std::size_t>(plain - made);
  }
  const std::size_t n = pos_.size();
  pos_old_ = pos_;
  vel_.assign(n, Vec2::Zero());
  acc_.assign(n, Vec2::Zero());
  xsph_.assign(n, Vec2::Zero());
  ext_force_.assign(n, Vec2::Zero());
  drho_.assign(n, 0.0);
  max_mu_.assign(n, 0.0);
}

// One lattice site: left out if inside a structure or closer than dx/2 to one
// (counted per water box by the caller),
// else a particle of hydrostatic density and mass rho * area.
void FluidModel::add_site(const Vec2& p, double top, double sx, double sy,
                          const std::vector<std::vector<Vec2>>& structures, double g) {
  // Closer than half the local spacing (dx fitted to the piece) is left out.
  // A site half a spacing from a face is kept even if the structure's settled outline
  // (the plate pre-stressed under its weight bulges by ~1e-7 m) or round-off
  // puts it a hair closer: 1 % of dx of tolerance, so that a whole column
  // beside the face is not left empty, a void of one dx that the water would
  // fall into at the start.
  const double min_gap = 0.98 * 0.5 * std::min(sx, sy);
  for (const auto& poly : structures) {
    if (poly.size() < 3) continue;
    bool excluded = point_in_polygon(p, poly);
    for (std::size_t e = 0; e < poly.size() && !excluded; ++e)
      if (distance_to_segment(p, poly[e], poly[(e + 1) % poly.size()]) < min_gap) excluded = true;
    if (excluded) return;
  }
  // Hydrostatic start (docs/physics.md section 3): rho from the Tait inverse of
  // rho0 g (H - y); mass = rho * cell area so that the lattice is the
  // compressed state at rest.
  const double rho = eos_.density(params_.density * g * (top - p.y()));
  pos_.push_back(p);
  rho_.push_back(rho);
  mass_.push_back(rho * sx * sy);
  ids_.push_back(static_cast<int>(ids_.size()));
}

// ---------------------------------------------------------------------------
// Neighbour search: mirror particles, binning, packing in cell order.

void FluidModel::sort_neighbour_data() {
  const std::size_t n = pos_.size();
  packed_.resize(n_all_);
  const std::vector<int>& order = grid_.order();
  const long n_all = static_cast<long>(n_all_);
#pragma omp parallel for num_threads(n_threads_) schedule(static)
  for (long k = 0; k < n_all; ++k) {
    const int a = order[k];
    const int src = all_src_[a];
    const double rho = all_rho_[a];
    packed_.x[k] = all_x_[a];
    packed_.y[k] = all_y_[a];
    packed_.vx[k] = all_vx_[a];
    packed_.vy[k] = all_vy_[a];
    packed_.rho[k] = rho;
    packed_.m[k] = all_m_[a];
    packed_.prho2[k] = eos_.pressure(rho) / (rho * rho);
    packed_.c[k] = eos_.sound_speed(rho);
    packed_.src[k] = src;
    packed_.real[k] = static_cast<std::size_t>(a) < n ? 1 : 0;
    packed_.kind[k] = all_kind_[a];
    packed_.wall[k] = all_wall_[a];
    packed_.eta[k] = all_eta_[a];
  }
}

// The seeds' entries after the particles', and the tank's images of every
// particle and seed.
void FluidModel::add_entries_and_tank_images(const std::vector<NeighbourSeed>& seeds,
                                             const std::vector<double>& rho_for_pressure, const Vec2& body) {
  const std::size_t n = pos_.size();
  const double sup = kernel_.support();
  const double L = tank_.length, H = tank_.height;
  const bool ghosts = boundary_->seeds_ghosts();
  // Tank walls: a particle within the support of a wall gets a mirror
  // image across it with the normal velocity reversed, the tangential kept
  // (free slip) or reversed (no slip), same mass; near a corner also the image across both walls. The image's
  // pressure is the particle's (`mirror`, as in the paper) or, by default,
  // continued with the body force, P_g = P_i + rho_i b . (x_g - x_i)
  // (`hydrostatic`): with equal pressures the wall pressure gradient vanishes
  // next to the wall, the first particle layer sinks and over-pressures the
  // floor by about 3 % at dx = 3 mm (docs/fluid.md).
  const bool hydrostatic_images = params_.wall_pressure == FluidParams::WallPressure::hydrostatic;
  // No-slip walls (fluid.walls: no_slip): the tangential velocity is reversed
  // too, so across one wall the image moves with -v; across both walls of a
  // corner with +v (the odd extension of a velocity that vanishes on both).
  const bool no_slip = params_.walls == FluidParams::Walls::no_slip;
  const double t_sign = no_slip ? -1.0 : 1.0;
  n_structure_images_ = 0;
  // The ghosts' accelerations, for their pressure (StructureBoundary::after_pack).
  if (ghosts) all_acc_.assign(n, Vec2::Zero());
  else all_acc_.clear();
  auto push = [&](double x, double y, double vx, double vy, double rho, int src, EntryKind kind, int wall, double eta,
                  double m, const Vec2& a) {
    if (ghosts) all_acc_.push_back(a);
    all_x_.push_back(x);
    all_y_.push_back(y);
    all_vx_.push_back(vx);
    all_vy_.push_back(vy);
    all_rho_.push_back(rho);
    all_src_.push_back(src);
    all_kind_.push_back(kind);
    all_wall_.push_back(wall);
    all_eta_.push_back(eta);
    all_m_.push_back(m);
    if (kind != EntryKind::particle) ++n_structure_images_;
  };
  // Tank images of the particles (EntryKind::particle), of the structure
  // images (structure_image) and of the ghosts (ghost_image: seen like
  // ghosts, no load).
  auto add_images = [&](std::size_t q) {
    const bool seed = q >= n;
    const NeighbourSeed* sd = seed ? &seeds[q - n] : nullptr;
    const Vec2 p0 = seed ? sd->x : pos_[q];
    const Vec2 v0 = seed ? sd->v : vel_eval_[q];
    const double rho0 = seed ? sd->rho : rho_for_pressure[q];
    const int src = seed ? sd->src : static_cast<int>(q);
    const EntryKind kind = seed ? sd->kind : EntryKind::particle;
    const EntryKind image_kind = kind == EntryKind::ghost ? EntryKind::ghost_image : kind;
    const int wall = seed ? sd->wall : -1;
    const double eta = seed ? sd->eta : 0.0;
    const double m = seed ? sd->m : mass_[q];
    const Vec2 a0 = seed ? sd->a : Vec2::Zero();
    if (seed) push(p0.x(), p0.y(), v0.x(), v0.y(), rho0, src, kind, wall, eta, m, a0);
    const double x = p0.x(), y = p0.y();
    const AxisReflections rx = axis_reflections(x, x, L, sup), ry = axis_reflections(y, y, H, sup);
    for (int a = 0; a < rx.n; ++a) {
      for (int b = 0; b < ry.n; ++b) {
        if (a == 0 && b == 0) continue;
        const double sx = rx.sign[a], sy = ry.sign[b];
        const double mx = rx.offset[a] + sx * x, my = ry.offset[b] + sy * y;
        const double rho_g = hydrostatic_images ? continued_density(eos_, rho0, p0, Vec2(mx, my), body) : rho0;
        // The tangential factor of a reflection across an x-wall acts on vy,
        // that of a y-wall on vx.
        const double fx = sx * (sy < 0.0 ? t_sign : 1.0);
        const double fy = sy * (sx < 0.0 ? t_sign : 1.0);
        push(mx, my, fx * v0.x(), fy * v0.y(), rho_g, src, image_kind, wall, eta, m, Vec2(sx * a0.x(), sy * a0.y()));
      }
    }
  };
  // Only the particles within the support of a wall have images: found in
  // parallel (share t is the t-th of n_threads_ equal index ranges, core/shares.h),
  // then imaged in index order, so the entries are in the order of a serial sweep.
  near_wall_.resize(static_cast<std::size_t>(n_threads_));
  for (std::vector<int>& part : near_wall_) part.clear();
#pragma omp parallel num_threads(n_threads_)
  for_own_shares(omp_get_thread_num(), omp_get_num_threads(), n_threads_, [&](int t) {
    std::vector<int>& mine = near_wall_[static_cast<std::size_t>(t)];
    const IndexRange r = share_of(n, t, n_threads_);
    for (std::size_t i = r.begin; i < r.end; ++i) {
      const double x = pos_[i].x(), y = pos_[i].y();
      if (x < sup || x > L - sup || y < sup || y > H - sup) mine.push_back(static_cast<int>(i));
    }
  });
  for (const std::vector<int>& part : near_wall_)
    for (const int q : part) add_images(static_cast<std::size_t>(q));
  for (std::size_t q = n; q < n + seeds.size(); ++q) add_images(q);
}

void FluidModel::build_neighbour_data(const std::vector<double>& rho_for_pressure, double t) {
  const auto t0 = Clock::now();
  const std::size_t n = pos_.size();

  all_x_.resize(n);
  all_y_.resize(n);
  all_vx_.resize(n);
  all_vy_.resize(n);
  all_rho_.resize(n);
  all_src_.resize(n);
  all_kind_.resize(n);
  all_wall_.resize(n);
  all_eta_.resize(n);
  all_m_.resize(n);
  const long n_real = static_cast<long>(n);
  // The velocity the rates see (predict_velocity): predicted here, or as stored.
  const double ph = predict_half_;
  predict_half_ = 0.0;
  vel_eval_.resize(n);
#pragma omp parallel for num_threads(n_threads_) schedule(static)
  for (long i = 0; i < n_real; ++i) {
    all_x_[i] = pos_[i].x();
    all_y_[i] = pos_[i].y();
    if (ph > 0.0) vel_eval_[i] = corrected_[i] ? vel_[i] : Vec2(vel_[i] + ph * (acc_[i] + ext_force_[i] / mass_[i]));
    all_vx_[i] = vel_eval_[i].x();
    all_vy_[i] = vel_eval_[i].y();
    all_rho_[i] = rho_for_pressure[i];
    all_src_[i] = static_cast<int>(i);
    all_kind_[i] = EntryKind::particle;
    all_wall_[i] = -1;
    all_eta_[i] = 0.0;
    all_m_[i] = mass_[i];
  }
  const Vec2 body = body_at(t);
  // The structure boundary's seeds (mirror images, ghosts: structure_boundary.h).
  std::vector<NeighbourSeed> seeds;
  boundary_->add_seeds(context(), edges_, {pos_, vel_eval_, rho_for_pressure, mass_, body}, seeds);
  add_entries_and_tank_images(seeds, rho_for_pressure, body);
  n_all_ = all_x_.size();
  grid_.build(all_x_.data(), all_y_.data(), n_all_, n_threads_);
  // Cells holding an image (only near walls and structures): the force pass
  // scans a cell left of a particle's column only for images.
  cell_has_image_.assign(static_cast<std::size_t>(grid_.n_cells()), 0);
  for (std::size_t a = n; a < n_all_; ++a) cell_has_image_[grid_.cell_index()[a]] = 1;

  sort_neighbour_data();
  boundary_->after_pack(context(), edges_, packed_, all_acc_, body);
  t_search_ += seconds_since(t0);
}

bool FluidModel::pair_allowed(double xi, double yi, int cell, int k) const {
  if (packed_.kind[k] == EntryKind::particle)
    return !boundary_->pair_barred(edges_, xi, yi, packed_.x[k], packed_.y[k], cell);
  return boundary_->sees(edges_, packed_, pos_, xi, yi, cell, k);
}

// The force pass. A pair of real particles is evaluated once, by the one
// earlier in the packed (row-major cell) order, and its equal-and-opposite
// rates are added to both (half the kernel and pair work of a gather); a pair
// with a mirror image only to the real particle. Every rate is then a sum in
// an order fixed by the grid alone, so the rates are bitwise the same for any
// thread count and schedule (the structures' loads and the energy terms are
// summed per thread, then in thread order): the grid's rows are cut into bands of `reach`
// rows, a particle's later partners lie in its own and the next band, so the
// even bands run in parallel, then the odd ones, without two threads writing
// the same particle. Within a band the sweep is row-major, as the packing.
// kVisc: 0 = Monaghan artificial viscosity, 1 = laminar viscosity; kKernel:
// fluid.kernel (kernel.h); kBudget: fluid.energy_terms.
//
// The pass is make_force_pass (constants and outputs), clear_rates,
// sweep_band over the bands (per particle particle_sums, per pair
// pair_interaction with pair_moments and pair_wall_load) and
// finish_force_pass (the per-thread sums). The pair helpers are forced
// inline, and the pair's statements keep one order: the pair loop is one
// loop, which the compiler vectorises across x and y.

constexpr int kMaxBlockRows = 8;  // 2 reach + 1 cell rows at most
constexpr int kPad = 16;          // doubles per thread in the power buffer: two cache lines

// What a force pass reads and writes: the pass's constants, the packed
// entries, and the rates' arrays.
struct ForcePass {
  long n = 0;
  Kernel2D K;
  double sup2, h, eta2, alpha, beta, four_nu, eps, delta_hc0, rho0_over_c02, bx, by, inv_w0;
  bool use_delta;
  int nx, ny, reach, n_bands;
  const int* order;
  const double *sx, *sy, *svx, *svy, *srho, *sm, *sp, *sc, *seta;
  const int *ssrc, *swall;
  const char* sreal;
  const EntryKind* skind;
  const char* has_image;
  const Vec2* normal;                // each structure edge's outward normal
  const std::array<double, 4>* L;    // the gradient correction, or null
  std::array<double, 4>* cgrad;      // the shifting's concentration gradients, or null
  std::array<double, 3>* moment;     // the kernel moment for the next step, or null
  Vec2 *acc, *xsph;
  double *drho_out, *mu_out, *diss_out;
  std::size_t n_walls;
  bool wall_images;                  // loads on the structures' edges
  Vec2 *acc_ghost, *acc_visc, *acc_image;
};

namespace {

// Real particle i of a pair: its index and state.
struct PairSelf {
  int i;
  double xi, yi, vxi, vyi, rhoi, mi, pi_, ci;
};

// What i's pairs add up to (its own half of each).
struct PairSums {
  double ax = 0.0, ay = 0.0, drho = 0.0, xx = 0.0, xy = 0.0, mu_max = 0.0;
  double diss = 0.0;                                                       // fluid.energy_terms
  double agx = 0.0, agy = 0.0, avx = 0.0, avy = 0.0, aix = 0.0, aiy = 0.0;  // by term
  double mxx = 0.0, mxy = 0.0, myy = 0.0;                                  // the kernel moment
  double cgx = 0.0, cgy = 0.0, ngx = 0.0, ngy = 0.0;                       // shifting
};

// The kernel moment (the next step's L and free-surface test) and the
// shifting's concentration gradients, both sides of a pair of particles.
[[gnu::always_inline]] inline void pair_moments(const ForcePass& P, const PairSelf& s, PairSums& a, int k, double dx,
                                                double dy, double w, double fr, bool real) {
  const double mj = P.sm[k], rhoj = P.srho[k];
  if (P.moment) {
    const double c = -fr / rhoj * mj;  // V_j (-dW/dr / r)
    a.mxx += c * dx * dx;
    a.mxy += c * dx * dy;
    a.myy += c * dy * dy;
    if (real) {
      std::array<double, 3>& mj3 = P.moment[P.ssrc[k]];
      const double vi = -fr / s.rhoi * s.mi;  // V_i (-dW/dr / r)
      mj3[0] += vi * dx * dx;
      mj3[1] += vi * dx * dy;
      mj3[2] += vi * dy * dy;
    }
  }
  if (P.cgrad) {
    const double wq = w * P.inv_w0, wq2 = wq * wq;
    const double fw = (1.0 + 0.2 * wq2 * wq2) * fr;
    const double vj = mj / rhoj;
    a.cgx += fw * dx * vj;
    a.cgy += fw * dy * vj;
    a.ngx += fr * dx * vj;
    a.ngy += fr * dy * vj;
    if (real) {
      std::array<double, 4>& cj = P.cgrad[P.ssrc[k]];
      const double vi = s.mi / s.rhoi;
      cj[0] -= fw * dx * vi;
      cj[1] -= fw * dy * vi;
      cj[2] -= fr * dx * vi;
      cj[3] -= fr * dy * vi;
    }
  }
}

// A structure image's or ghost's pair: the structure's load, and what a
// ghost gives the water. `pax, pay`: the pair's acceleration of i; `work`:
// m_j cont - dd m_j / rho_j, i's density rate from the pair.
[[gnu::always_inline]] inline void pair_wall_load(const ForcePass& P, const PairSelf& s, PairSums& a, int k,
                                                  double pax, double pay, double work, Vec2* my_walls,
                                                  double* my_power) {
  const double mi = s.mi;
  if (P.skind[k] == EntryKind::ghost) {
    // A ghost's share: the whole pair force, equal and opposite, at its foot.
    const int wall = P.swall[k];
    const double eta = P.seta[k];
    const Vec2 f(-mi * pax, -mi * pay);
    my_walls[2 * wall] += (1.0 - eta) * f;
    my_walls[2 * wall + 1] += eta * f;
    // What the pair gives the water: m_i a . v_i, and m_i p_i / rho_i^2 drho_i.
    a.agx += pax;
    a.agy += pay;
    my_power[kGhostInternal] += mi * s.pi_ * work;
  } else if (P.skind[k] == EntryKind::structure_image) {
    // The wall's share: the normal component, equal and opposite,
    // lumped at the ends of the edge the image was made across, at the
    // source's foot. A free-slip wall takes no tangential load; the
    // images' tangential push (e.g. the vertical pressure gradient they
    // complete beside a vertical face) stands for water beyond the
    // wall, not for a traction on it.
    const int wall = P.swall[k];
    const double eta = P.seta[k];
    const Vec2& nrm = P.normal[wall];
    const Vec2 f = -mi * (nrm.x() * pax + nrm.y() * pay) * nrm;
    my_walls[2 * wall] += (1.0 - eta) * f;
    my_walls[2 * wall + 1] += eta * f;
  }
}

// One pair: real particle i (s) with packed entry k at x_i - x_k = (dx, dy),
// r2 = dx^2 + dy^2 within the support; its rates on i into `a`, on j (a real
// particle) directly.
template <bool kBarriers, int kVisc, KernelType kKernel, bool kBudget>
[[gnu::always_inline]] inline void pair_interaction(const ForcePass& P, const PairSelf& s, PairSums& a, int k,
                                                    double dx, double dy, double r2, bool real, bool structure_image,
                                                    Vec2* my_walls, double* my_power) {
  const double mi = s.mi, rhoi = s.rhoi, pi_ = s.pi_;
  const double r = std::sqrt(r2);
  double w, fr;  // W and (dW/dr)/r
  P.K.template evaluate<kKernel>(r, w, fr);
  const double mj = P.sm[k], rhoj = P.srho[k];
  const double inv_rho_bar = 2.0 / (rhoi + rhoj);
  const double dvx = s.vxi - P.svx[k], dvy = s.vyi - P.svy[k];
  const double vr = dvx * dx + dvy * dy;
  // The gradient's direction: r_ij, or (L_i + L_j)/2 r_ij for two
  // particles and L_i r_ij with an image or ghost when corrected;
  // continuity and momentum share it, so the pair's pressure work
  // is the internal energy it changes (energy is conserved).
  double ex = dx, ey = dy;
  if (P.L) {
    const std::array<double, 4>& li = P.L[s.i];
    const std::array<double, 4>& lj = real ? P.L[P.ssrc[k]] : li;
    ex = 0.5 * ((li[0] + lj[0]) * dx + (li[1] + lj[1]) * dy);
    ey = 0.5 * ((li[2] + lj[2]) * dx + (li[3] + lj[3]) * dy);
  }
  const double cont = (dvx * ex + dvy * ey) * fr;  // continuity, times m of the other (vr fr uncorrected)
  double pij = pi_ + P.sp[k];
  double mu = 0.0;
  double visc = 0.0;  // the viscous part of pij
  if constexpr (kVisc == 0) {
    if (vr < 0.0) {  // approaching pairs only (Monaghan 1992)
      mu = -P.h * vr / (r2 + P.eta2);
      visc = (P.alpha * 0.5 * (s.ci + P.sc[k]) * mu + P.beta * mu * mu) * inv_rho_bar;
      pij += visc;
    }
  }
  const double fp = pij * fr;
  // Momentum per mass of the other: -gx, -gy on i, +gx, +gy on j.
  double gx = fp * ex, gy = fp * ey;
  double fv = 0.0;  // laminar: the viscous force per m_i m_j and relative velocity
  pair_moments(P, s, a, k, dx, dy, w, fr, real);
  if constexpr (kVisc == 1) {
    fv = P.four_nu * fr * r2 * 0.5 * inv_rho_bar / (r2 + P.eta2);
    gx -= fv * dvx;
    gy -= fv * dvy;
    mu = P.h * std::abs(vr) / (r2 + P.eta2);
  }
  double dd = 0.0;  // delta-SPH, times m_j / rho_j on i and -m_i / rho_i on j
  if (P.use_delta) {
    // Density difference minus its hydrostatic part rho0 b . (x_j - x_i) / c0^2
    // (linearised Fourtakas et al. 2019), so a column at rest is not diffused.
    const double diff = (rhoj - rhoi) + P.rho0_over_c02 * (P.bx * dx + P.by * dy);
    dd = P.delta_hc0 * 2.0 * diff * fr * r2 / (r2 + P.eta2);
  }
  // XSPH, times m of the other; not towards a ghost (free slip).
  const double wv = kBarriers && P.skind[k] >= EntryKind::ghost ? 0.0 : inv_rho_bar * w;
  const double pax = -mj * gx, pay = -mj * gy;
  a.ax += pax;
  a.ay += pay;
  a.drho += mj * cont - dd * mj / rhoj;
  a.xx -= mj * wv * dvx;
  a.xy -= mj * wv * dvy;
  a.mu_max = a.mu_max < mu ? mu : a.mu_max;  // std::max, whose reference would keep `a` in memory
  if constexpr (kBudget) {
    if (real) {
      // The viscous force per m_i m_j on i, and the diffusion's
      // power through both internal energies (p / rho^2 drho).
      const double gvx = visc * fr * ex - fv * dvx, gvy = visc * fr * ey - fv * dvy;
      a.avx -= mj * gvx;
      a.avy -= mj * gvy;
      P.acc_visc[P.ssrc[k]] += Vec2(mi * gvx, mi * gvy);
      const double pd = mi * mj * dd * (P.sp[k] / rhoi - pi_ / rhoj);
      my_power[kDiffusion] += pd;
      // The pair's dissipation, half to each (at the rates' velocity, vel_eval_).
      const double lost = 0.5 * (mi * mj * (visc * cont - fv * (dvx * dvx + dvy * dvy)) - pd);
      a.diss += lost;
      P.diss_out[P.ssrc[k]] += lost;
    } else if (!(P.wall_images && P.skind[k] == EntryKind::ghost)) {
      a.aix += pax;
      a.aiy += pay;
      my_power[kImageInternal] += mi * pi_ * (mj * cont - dd * mj / rhoj);
    }
  }
  if (real) {
    const int j = P.ssrc[k];
    P.acc[j] += Vec2(mi * gx, mi * gy);
    P.drho_out[j] += mi * cont + dd * mi / rhoi;
    P.xsph[j] += Vec2(mi * wv * dvx, mi * wv * dvy);
    P.mu_out[j] = std::max(P.mu_out[j], mu);
  }
  if (kBarriers && structure_image && P.wall_images)
    pair_wall_load(P, s, a, k, pax, pay, mj * cont - dd * mj / rhoj, my_walls, my_power);
}

}  // namespace

ForcePass FluidModel::make_force_pass() {
  ForcePass P;
  P.n = static_cast<long>(pos_.size());
  P.K = kernel_;
  P.sup2 = P.K.support() * P.K.support();
  P.h = P.K.h;
  P.eta2 = params_.viscosity.eta2 * P.h * P.h;
  P.alpha = params_.viscosity.alpha;
  P.beta = params_.viscosity.beta;
  P.four_nu = 4.0 * params_.viscosity.nu;
  P.eps = params_.xsph;
  P.delta_hc0 = params_.delta * P.h * eos_.c0;
  P.use_delta = params_.delta > 0.0;
  P.rho0_over_c02 = eos_.rho0 / (eos_.c0 * eos_.c0);
  P.bx = body_now_.x();
  P.by = body_now_.y();
  P.nx = grid_.nx();
  P.ny = grid_.ny();
  P.reach = grid_.reach();
  SEICHE_CHECK(2 * P.reach + 1 <= kMaxBlockRows, "force pass: cell-grid reach too large");
  P.n_bands = (P.ny + P.reach - 1) / P.reach;
  P.order = grid_.order().data();
  P.sx = packed_.x.data();
  P.sy = packed_.y.data();
  P.svx = packed_.vx.data();
  P.svy = packed_.vy.data();
  P.srho = packed_.rho.data();
  P.sm = packed_.m.data();
  P.sp = packed_.prho2.data();
  P.sc = packed_.c.data();
  P.seta = packed_.eta.data();
  P.ssrc = packed_.src.data();
  P.swall = packed_.wall.data();
  P.sreal = packed_.real.data();
  P.skind = packed_.kind.data();
  P.has_image = cell_has_image_.data();
  P.normal = edges_.normal.data();
  P.L = params_.gradient_correction == FluidParams::GradientCorrection::kernel ? grad_L_.data() : nullptr;
  // The kernel moment M_i, for the next step's L_i and free-surface test.
  const bool shifting = params_.shifting == FluidParams::Shifting::fickian;
  const bool sum_moment = P.L || shifting || params_.free_surface == FluidParams::FreeSurface::no_tension;
  if (shifting) shift_grad_.resize(pos_.size());
  P.cgrad = shifting ? shift_grad_.data() : nullptr;
  P.inv_w0 = 1.0 / P.K.value(params_.dx);
  if (sum_moment) grad_M_.resize(pos_.size());
  P.moment = sum_moment ? grad_M_.data() : nullptr;
  P.acc = acc_.data();
  P.xsph = xsph_.data();
  P.drho_out = drho_.data();
  P.mu_out = max_mu_.data();
  // Loads on the walls whose images the particles meet, per thread (summed
  // in thread order afterwards, so the result depends on the thread count only).
  P.n_walls = wall_loads_.size();
  P.wall_images = any_barrier_ && P.n_walls > 0;
  if (P.wall_images) wall_buffer_.assign(2 * P.n_walls * static_cast<std::size_t>(n_threads_), Vec2::Zero());
  static_assert(kTerms <= kPad, "energy terms: one padded block per thread");
  power_buffer_.assign(kPad * static_cast<std::size_t>(n_threads_), 0.0);
  const bool budget = params_.energy_terms;
  if (budget) dissipation_rate_.assign(pos_.size(), 0.0);
  P.diss_out = budget ? dissipation_rate_.data() : nullptr;
  // The accelerations by term whose kinetic work is summed with the step's
  // full velocity afterwards (account_work): the ghosts', and with the budget
  // the viscosity's (between particles) and the images'.
  // Kept between passes (sized once); only with ghosts or the budget.
  term_acc_.resize(budget ? 3 : P.wall_images ? 1 : 0);
  for (auto& a : term_acc_) a.resize(pos_.size());
  P.acc_ghost = term_acc_.empty() ? nullptr : term_acc_[0].data();
  P.acc_visc = budget ? term_acc_[1].data() : nullptr;
  P.acc_image = budget ? term_acc_[2].data() : nullptr;
  return P;
}

// Within the pass's parallel region: every rate set to zero.
void FluidModel::clear_rates(const ForcePass& P) {
  const bool budget = P.acc_visc != nullptr;
#pragma omp for schedule(static)
  for (long i = 0; i < P.n; ++i) {
    P.acc[i].setZero();
    P.xsph[i].setZero();
    if (P.acc_ghost) P.acc_ghost[i].setZero();
    if (budget) P.acc_visc[i].setZero(), P.acc_image[i].setZero();
    P.drho_out[i] = 0.0;
    P.mu_out[i] = 0.0;
    if (P.moment) P.moment[i] = {0.0, 0.0, 0.0};
    if (P.cgrad) P.cgrad[i] = {0.0, 0.0, 0.0, 0.0};
  }
}

// The pairs of the real particle in packed slot ki (in `cell`, whose block
// spans rows y0..y1), and its own sums written once.
template <bool kBarriers, int kVisc, KernelType kKernel, bool kBudget>
[[gnu::always_inline]] inline void FluidModel::particle_sums(const ForcePass& P, int cell, int cx, int cy, int ki, bool check, int y0, int y1,
                               const bool* lower_images, Vec2* my_walls, double* my_power) const {
  const PairSelf s{P.order[ki], P.sx[ki], P.sy[ki], P.svx[ki], P.svy[ki], P.srho[ki], P.sm[ki], P.sp[ki], P.sc[ki]};
  PairSums a;
  for (int row = y0; row <= y1; ++row) {
    int b = 0, e = 0;
    grid_.row_slice(cx, row, b, e);
    if (row <= cy && !lower_images[row - y0]) b = row < cy ? e : ki + 1;
    for (int k = b; k < e; ++k) {
      const double dx = s.xi - P.sx[k], dy = s.yi - P.sy[k];
      const double r2 = dx * dx + dy * dy;
      if (r2 >= P.sup2) continue;
      const bool real = P.sreal[k] != 0;
      if (real && k <= ki) continue;  // taken by the other
      bool structure_image = false;
      if constexpr (kBarriers) {
        structure_image = P.skind[k] != EntryKind::particle;
        if ((check || structure_image) && !pair_allowed(s.xi, s.yi, cell, k)) continue;
      }
      pair_interaction<kBarriers, kVisc, kKernel, kBudget>(P, s, a, k, dx, dy, r2, real, structure_image, my_walls,
                                                           my_power);
    }
  }
  const int i = s.i;
  P.acc[i] += Vec2(a.ax, a.ay);
  if (P.cgrad) {
    P.cgrad[i][0] += a.cgx;
    P.cgrad[i][1] += a.cgy;
    P.cgrad[i][2] += a.ngx;
    P.cgrad[i][3] += a.ngy;
  }
  if (P.moment) {
    P.moment[i][0] += a.mxx;
    P.moment[i][1] += a.mxy;
    P.moment[i][2] += a.myy;
  }
  P.drho_out[i] += a.drho;
  if (P.acc_ghost) P.acc_ghost[i] += Vec2(a.agx, a.agy);
  if constexpr (kBudget) {
    P.diss_out[i] += a.diss;
    P.acc_visc[i] += Vec2(a.avx, a.avy);
    P.acc_image[i] += Vec2(a.aix, a.aiy);
  }
  P.xsph[i] += Vec2(a.xx, a.xy);
  P.mu_out[i] = P.mu_out[i] < a.mu_max ? a.mu_max : P.mu_out[i];  // std::max, by value
}

// One band of `reach` cell rows, row-major. The pass is copied here: the
// compiler then knows that no rate written through its pointers changes it.
template <bool kBarriers, int kVisc, KernelType kKernel, bool kBudget>
void FluidModel::sweep_band(const ForcePass& pass, int band, Vec2* my_walls, double* my_power) const {
  const ForcePass P = pass;
  const int nx = P.nx, reach = P.reach;
  const int y_end = std::min(P.ny, (band + 1) * reach);
  for (int cy = band * reach; cy < y_end; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      const int cell = cy * nx + cx;
      if (grid_.cell_begin(cell) == grid_.cell_begin(cell + 1)) continue;
      const bool check = kBarriers && edges_.block_start[cell] != edges_.block_start[cell + 1];
      int y0 = 0, y1 = 0;
      grid_.block_rows(cy, y0, y1);
      // Up to a particle's own slot only images count: the rows below,
      // and the own row's cells up to the own one, are scanned only if
      // they hold an image (the same for every particle of the cell).
      bool lower_images[kMaxBlockRows] = {};
      for (int row = y0; row <= cy; ++row) {
        const int c1 = row < cy ? std::min(nx - 1, cx + reach) : cx;
        for (int c = std::max(0, cx - reach); c <= c1; ++c)
          lower_images[row - y0] = lower_images[row - y0] || P.has_image[row * nx + c] != 0;
      }
      for (int ki = grid_.cell_begin(cell); ki < grid_.cell_begin(cell + 1); ++ki) {
        if (!P.sreal[ki]) continue;
        particle_sums<kBarriers, kVisc, kKernel, kBudget>(P, cell, cx, cy, ki, check, y0, y1, lower_images, my_walls,
                                                          my_power);
      }
    }
  }
}

template <bool kBarriers, int kVisc, KernelType kKernel, bool kBudget>
void FluidModel::force_loop() {
  const ForcePass P = make_force_pass();
#pragma omp parallel num_threads(n_threads_)
  {
    const int th = omp_get_thread_num(), nt = omp_get_num_threads();
    Vec2* my_walls = P.wall_images ? wall_buffer_.data() + 2 * P.n_walls * th : nullptr;
    double* my_power = power_buffer_.data() + kPad * th;
#pragma omp single
    split_bands(P, nt);
    clear_rates(P);
    for (int colour = 0; colour < 2; ++colour) {
      const int* first = band_split_.data() + colour * (nt + 1);
      for (int q = first[th]; q < first[th + 1]; ++q)
        sweep_band<kBarriers, kVisc, kKernel, kBudget>(P, colour + 2 * q, my_walls, my_power);
#pragma omp barrier
    }
#pragma omp for schedule(static)
    for (long i = 0; i < P.n; ++i) P.xsph[i] *= P.eps;
  }
  finish_force_pass(P);
}

// Each colour's bands (colour, colour + 2, ...) cut into one run of adjacent
// bands per thread, with about equal numbers of entries. The particles are
// stored in cell order (reorder_by_cell), so a thread sweeps the particles
// whose state its own share of the per-particle loops (schedule(static), by
// index) wrote, and the entries its share of the packing wrote; with every
// other band to each thread, half of the pass's data moved between the
// cores. Which thread sweeps a band does not change the order in which a
// particle's rates are added, so the rates are as before, bit for bit.
void FluidModel::split_bands(const ForcePass& P, int n_threads) {
  band_split_.assign(2 * static_cast<std::size_t>(n_threads + 1), 0);
  auto entries = [&](int band) {
    const int r0 = band * P.reach, r1 = std::min(P.ny, r0 + P.reach);
    return static_cast<long>(grid_.cell_begin(r1 * P.nx) - grid_.cell_begin(r0 * P.nx));
  };
  for (int colour = 0; colour < 2; ++colour) {
    int* first = band_split_.data() + colour * (n_threads + 1);
    const int n_colour = (P.n_bands - colour + 1) / 2;  // bands colour, colour + 2, ... below n_bands
    long total = 0;
    for (int q = 0; q < n_colour; ++q) total += entries(colour + 2 * q);
    long sum = 0;
    int q = 0;
    for (int t = 1; t < n_threads; ++t) {
      // A band goes to the earlier thread while its middle is below the thread's share.
      for (; q < n_colour; ++q) {
        const long w = entries(colour + 2 * q);
        if (2 * sum + w > 2 * total * t / n_threads) break;
        sum += w;
      }
      first[t] = q;
    }
    first[n_threads] = n_colour;
  }
}

// The per-thread power and wall-load buffers summed in thread order.
void FluidModel::finish_force_pass(const ForcePass& P) {
  for (int c = 0; c < kTerms; ++c) {
    power_[c] = 0.0;
    for (int th = 0; th < n_threads_; ++th) power_[c] += power_buffer_[kPad * th + c];
  }
  if (P.wall_images) {
    for (auto& l : wall_loads_) l = {};
    for (int th = 0; th < n_threads_; ++th)
      for (std::size_t w = 0; w < P.n_walls; ++w) {
        wall_loads_[w].fa += wall_buffer_[2 * (P.n_walls * th + w)];
        wall_loads_[w].fb += wall_buffer_[2 * (P.n_walls * th + w) + 1];
      }
  }
}

template <KernelType kKernel>
void FluidModel::force_loop_for(bool laminar) {
  if (params_.energy_terms) {
    if (any_barrier_) laminar ? force_loop<true, 1, kKernel, true>() : force_loop<true, 0, kKernel, true>();
    else laminar ? force_loop<false, 1, kKernel, true>() : force_loop<false, 0, kKernel, true>();
  } else {
    if (any_barrier_) laminar ? force_loop<true, 1, kKernel, false>() : force_loop<true, 0, kKernel, false>();
    else laminar ? force_loop<false, 1, kKernel, false>() : force_loop<false, 0, kKernel, false>();
  }
}

void FluidModel::compute_rates(double t) {
  body_now_ = body_at(t);
  build_neighbour_data(rho_eval_, t);
  const auto t0 = Clock::now();
  const bool correct = params_.gradient_correction == FluidParams::GradientCorrection::kernel;
  if (correct && grad_L_.size() != pos_.size()) gather_gradient_correction();
  const bool laminar = params_.viscosity.model == ViscosityParams::Model::laminar;
  if (params_.kernel == KernelType::wendland_c2) force_loop_for<KernelType::wendland_c2>(laminar);
  else force_loop_for<KernelType::cubic_spline>(laminar);
  const Vec2 b = body_at(t);
  const long n = static_cast<long>(pos_.size());
  double a2_max = 0.0, mu_max = 0.0;
#pragma omp parallel for num_threads(n_threads_) schedule(static) reduction(max : a2_max, mu_max)
  for (long i = 0; i < n; ++i) {
    acc_[i] += b;
    a2_max = std::max(a2_max, acc_[i].squaredNorm());
    mu_max = std::max(mu_max, max_mu_[i]);
  }
  a_max_ = std::sqrt(a2_max);
  mu_max_ = mu_max;
  t_force_ += seconds_since(t0);
}

// L_i = M_i^-1 with M_i = sum_j V_j (x_j - x_i) (x) grad W_ij over every
// partner the force pass sees (images and ghosts included), V_j = m_j / rho_j:
// then sum_j V_j (p_j - p_i) L_i grad W_ij is exact for a linear p. At the free
// surface M_i lacks the missing half of the support; there (an eigenvalue of
// M_i below 0.75, Marrone et al. 2010's interior bound) L_i = I.
//
// The force pass sums M_i beside the forces at no extra pair work, and the
// next step uses its L_i (begin_step): a lag of one step, in which a particle
// moves by about 1e-4 dx. Within a step L_i is fixed, so a redone final pass
// (the coupler's load pass) is the pass it redoes. The first pass, and the
// initial pass redone against new barriers, gather M_i on their own.
namespace {
// A free-surface particle: its moment's smaller eigenvalue is below 0.75
// (1.0145 with a full support on the lattice).
bool at_free_surface(double mxx, double mxy, double myy) {
  return 0.5 * (mxx + myy) - std::hypot(0.5 * (mxx - myy), mxy) < 0.75;
}

std::array<double, 4> inverse_moment(double mxx, double mxy, double myy) {
  const double det = mxx * myy - mxy * mxy;
  if (at_free_surface(mxx, mxy, myy) || det <= 0.0) return {1.0, 0.0, 0.0, 1.0};
  return {myy / det, -mxy / det, -mxy / det, mxx / det};
}

// The potential energy a particle of mass m gains when it is moved by d off
// its velocity (shifting, XSPH's part of the drift): the energy budget counts
// it as work done on the water (fluid.energy_terms).
double potential_energy_change(double m, const Vec2& gravity, const Vec2& d) { return -m * gravity.dot(d); }
}  // namespace

// fluid.free_surface: no_tension. A free-surface particle's density is
// raised to rho0 if below, before the step's first kick: its pressure is not
// negative, so the surface takes no tension, and a particle that leaves the
// water keeps rho0 instead of stretching on with its last neighbours. The
// moment is the last force pass's, as for L_i; the interior is untouched.
void FluidModel::hold_surface_density() {
  if (grad_M_.size() != pos_.size()) return;
  const long n = static_cast<long>(pos_.size());
  const double rho0 = eos_.rho0;
  double work = 0.0;  // the internal energy the hold takes (fluid.energy_terms)
#pragma omp parallel for num_threads(n_threads_) schedule(static) reduction(+ : work)
  for (long i = 0; i < n; ++i) {
    const std::array<double, 3>& m = grad_M_[i];
    if (rho_[i] < rho0 && at_free_surface(m[0], m[1], m[2])) {
      work += mass_[i] * (eos_.internal_energy(rho0) - eos_.internal_energy(rho_[i]));
      rho_[i] = rho0;
    }
  }
  work_[kSurfaceHold] += work;
}

void FluidModel::gather_gradient_correction() {
  const long n = static_cast<long>(pos_.size());
  grad_L_.resize(pos_.size());
#pragma omp parallel for num_threads(n_threads_) schedule(static)
  for (long i = 0; i < n; ++i) {
    double mxx = 0.0, mxy = 0.0, myy = 0.0;
    for_each_partner(static_cast<std::size_t>(i), [&](int k, double dx, double dy, double r2) {
      if (r2 == 0.0) return;
      const double c = -packed_.m[k] / packed_.rho[k] * kernel_.derivative_over_r(std::sqrt(r2));
      mxx += c * dx * dx;
      mxy += c * dx * dy;
      myy += c * dy * dy;
    });
    grad_L_[i] = inverse_moment(mxx, mxy, myy);
  }
}

void FluidModel::update_gradient_correction() {
  const long n = static_cast<long>(pos_.size());
#pragma omp parallel for num_threads(n_threads_) schedule(static)
  for (long i = 0; i < n; ++i) {
    const std::array<double, 3>& m = grad_M_[i];
    grad_L_[i] = inverse_moment(m[0], m[1], m[2]);
  }
}

void FluidModel::shepard_filter() {
  // rho_i = sum_j m_j W_ij / sum_j (m_j / rho_j) W_ij, self included, at the
  // final positions (the neighbour data are those of the last force pass).
  const long n = static_cast<long>(pos_.size());
  for (std::size_t k = 0; k < n_all_; ++k)
    if (packed_.src[k] >= 0) packed_.rho[k] = rho_[packed_.src[k]];  // ghosts keep their extrapolated density
  std::vector<double> out(pos_.size());
#pragma omp parallel for num_threads(n_threads_) schedule(static)
  for (long i = 0; i < n; ++i) {
    double num = 0.0, den = 0.0;
    for_each_partner(static_cast<std::size_t>(i), [&](int k, double, double, double r2) {
      const double w = kernel_.value(std::sqrt(r2));
      num += packed_.m[k] * w;
      den += packed_.m[k] / packed_.rho[k] * w;
    });
    out[i] = den > 0.0 ? num / den : rho_[i];
  }
  rho_.swap(out);
}

// fluid.shifting: fickian (Sun et al. 2017's delta+-SPH shifting): dr_i =
// -D sum_j [1 + 0.2 (W_ij/W(dx))^4] grad_i W_ij V_j with D = 4 Ma c0 h dt,
// Ma = 0.1, from the last force pass's sums. The sum points to where the
// neighbours are denser, so a particle moves to the sparser side, and a
// pair that draws together is pushed apart again. At the free surface (the
// moment's test) the part along the plain gradient, the surface normal, is
// taken out, so the surface does not move outwards; a particle with no
// neighbours is not shifted.
void FluidModel::shift_particles(double dt) {
  if (shift_grad_.size() != pos_.size() || grad_M_.size() != pos_.size()) return;
  const long n = static_cast<long>(pos_.size());
  const double D = 4.0 * 0.1 * eos_.c0 * kernel_.h * dt;
  const Vec2 gravity = body_.gravity;
  double work = 0.0;  // the potential energy the shifts change (fluid.energy_terms)
#pragma omp parallel for num_threads(n_threads_) schedule(static) reduction(+ : work)
  for (long i = 0; i < n; ++i) {
    const std::array<double, 4>& g = shift_grad_[i];
    Vec2 d(-D * g[0], -D * g[1]);
    const std::array<double, 3>& m = grad_M_[i];
    if (at_free_surface(m[0], m[1], m[2])) {
      const Vec2 nrm(g[2], g[3]);
      const double n2 = nrm.squaredNorm();
      d = n2 > 0.0 ? Vec2(d - (d.dot(nrm) / n2) * nrm) : Vec2::Zero();
    }
    pos_[i] += d;
    work += potential_energy_change(mass_[i], gravity, d);
  }
  work_[kShifting] += work;
}

// ---------------------------------------------------------------------------
// Time stepping (kick-drift-kick).

// fluid.settle_time: before the first step, the water is stepped for that
// long under b(0), with the barriers as the coupler sets them (the
// structures held where they start, or bent into it: coupling.bend_in), and
// all its velocities are set to zero at each peak of its kinetic energy (kinetic damping, Cundall 1976's dynamic
// relaxation), so the misfit of the lattice around a structure that starts
// deformed goes out as motion that is stopped, not as heat or noise. The run
// then starts at rest from the settled state, at t = 0 and step 0. A coupler
// keeps the particles out of the structures it holds (and may bend them in)
// between each settling step's drift and force pass.
void FluidModel::settle() {
  settled_ = true;
  settling_ = true;
  double t = 0.0, e_prev = 0.0;
  std::int64_t steps = 0;
  while (t < params_.settle_time) {
    // The run's own step rule: time.dt if fixed (the runner checks it
    // against the scene's limit before the run), else time.dt_factor times the limit.
    const double dt = fixed_dt_ > 0.0 ? std::min(fixed_dt_, stable_dt()) : dt_safety_ * stable_dt();
    try {
      begin_step(0.0, dt);
      if (settling_step_) settling_step_(t, dt);
      end_step(0.0, dt);
    } catch (const RunError& e) {
      throw RunError(std::string(e.what()) + ", while settling before t = 0 (settling step " +
                     std::to_string(steps + 1) + ", " + std::to_string(t) + " s of " +
                     std::to_string(params_.settle_time) + " s)");
    }
    t += dt;
    ++steps;
    if (start_progress_) start_progress_(std::min(t, params_.settle_time), params_.settle_time, static_cast<long>(steps));
    double e = kinetic_energy();
    if (e < e_prev) {
      for (Vec2& v : vel_) v.setZero();
      e = 0.0;
    }
    e_prev = e;
  }
  for (Vec2& v : vel_) v.setZero();
  settling_ = false;
  n_settle_steps_ = steps;
  n_steps_ = 0;
  time_ = 0.0;
  n_reflections_ = 0;  // the run's counters and timings start with the run
  t_search_ = t_force_ = 0.0;
  for (double& w : work_) w = 0.0;  // the energy series too
  dissipated_.clear();
  rho_eval_ = rho_;
  vel_eval_ = vel_;
  grad_L_.clear();
  compute_rates(0.0);
}

void FluidModel::begin_step(double t, double dt) {
  start();  // settles once, before the first step, if the caller did not
  SEICHE_CHECK(!in_step_, "begin_step called twice without end_step");
  SEICHE_CHECK(dt > 0.0, "time step must be positive");
  if (params_.reorder_every > 0 && n_steps_ > 0 && n_steps_ % params_.reorder_every == 0) reorder_by_cell();
  if (params_.gradient_correction == FluidParams::GradientCorrection::kernel && grad_M_.size() == pos_.size())
    update_gradient_correction();
  if (params_.free_surface == FluidParams::FreeSurface::no_tension) hold_surface_density();
  const long n = static_cast<long>(pos_.size());
  rho_eval_.resize(pos_.size());
  corrected_.assign(pos_.size(), 0);
  pos_old_ = pos_;
  const double half = 0.5 * dt;
#pragma omp parallel for num_threads(n_threads_) schedule(static)
  for (long i = 0; i < n; ++i) {
    vel_[i] += half * acc_[i];
    rho_[i] += half * drho_[i];                   // rho at t + dt/2
    rho_eval_[i] = rho_[i] + half * drho_[i];     // predicted rho at t + dt for the pressure
    pos_[i] += dt * (vel_[i] + xsph_[i]);
    ext_force_[i].setZero();
  }
  if (params_.energy_terms && params_.xsph > 0.0) {
    // XSPH moves a particle off its velocity: the potential energy it changes.
    double work = 0.0;
#pragma omp parallel for num_threads(n_threads_) schedule(static) reduction(+ : work)
    for (long i = 0; i < n; ++i) work += potential_energy_change(mass_[i], body_.gravity, dt * xsph_[i]);
    work_[kXsph] += work;
  }
  if (params_.shifting == FluidParams::Shifting::fickian) shift_particles(dt);
  in_step_ = true;
  step_dt_ = dt;
  enforce_walls(t + dt);
}

// The rates at t + dt see the velocity at t + dt, predicted with the last
// rates: v(n+1/2) + dt/2 (a + f_ext / m). With v(n+1/2) itself the
// continuity equation would lag the momentum equation by half a step, and
// the pressure's work and the internal energy it changes would differ by
// dt/2 m a . a, an energy source of first order in dt that the water's
// pressure noise feeds on (docs/fluid.md, "The energy budget"). A particle
// the contact corrected in this step keeps v(n+1/2), which the contact set:
// the last rates' push into the structure is what the contact took away,
// and predicted on top it would make the continuity equation see the
// particle leave the water it touches, step after step, while it stays on
// the face (a particle held on the paper plate's tip lost density to 499
// kg/m^3 in C1 at 1.5 mm).
void FluidModel::predict_velocity(double dt) { predict_half_ = 0.5 * dt; }  // the next neighbour search predicts

void FluidModel::correct(std::size_t i, const Vec2& dx, const Vec2& dv) {
  SEICHE_CHECK(in_step_, "correct() must be called between begin_step and end_step");
  SEICHE_CHECK(i < pos_.size(), "particle index out of range");
  pos_[i] += dx;
  vel_[i] += dv;
  corrected_[i] = 1;
}

void FluidModel::add_force(std::size_t i, const Vec2& f) {
  SEICHE_CHECK(in_step_, "add_force() must be called between begin_step and end_step");
  SEICHE_CHECK(i < pos_.size(), "particle index out of range");
  ext_force_[i] += f;
}

// The step's last half kick with the rates at t + dt and the coupler's
// forces; -dt/2 takes it back (a redone final pass, barriers.cc).
void FluidModel::final_half_kick(double half) {
  const long n = static_cast<long>(pos_.size());
#pragma omp parallel for num_threads(n_threads_) schedule(static)
  for (long i = 0; i < n; ++i) {
    vel_[i] += half * (acc_[i] + ext_force_[i] / mass_[i]);
    rho_[i] += half * drho_[i];
  }
}

void FluidModel::end_step(double t, double dt) {
  SEICHE_CHECK(in_step_, "end_step called without begin_step");
  SEICHE_CHECK(dt == step_dt_, "end_step dt differs from begin_step dt");
  enforce_walls(t + dt);  // corrections may have moved particles
  predict_velocity(dt);
  compute_rates(t + dt);
  account_work(dt, false);
  final_half_kick(0.5 * dt);
  in_step_ = false;
  ++n_steps_;
  time_ = t + dt;
  if (params_.shepard_every > 0 && n_steps_ % params_.shepard_every == 0) shepard_filter();
  check_state(time_);
}

// The rates at t + dt kick the water over dt (half in this step, half in the
// next), so their power counts for dt; a redone final pass replaces it. The
// surface hold's, the shifting's and XSPH's work are not rates: they add their own.
void FluidModel::account_work(double dt, bool redo) {
  // A force held over the two half kicks of the step's end, from v(n+1/2)
  // to v(n+3/2), does m a . v(n+1) dt of work: with the half-step velocity
  // alone the sum would miss dt^2 / 2 sum m a_term . a, which the water's
  // acoustic noise makes a drift of the budget.
  const long n = static_cast<long>(pos_.size());
  const double half = 0.5 * dt;
  auto v_full = [&](long i) { return Vec2(vel_[i] + half * (acc_[i] + ext_force_[i] / mass_[i])); };
  const int kinetic[3] = {kGhostKinetic, kViscosity, kImageKinetic};
  for (std::size_t c = 0; c < term_acc_.size(); ++c) {
    const std::vector<Vec2>& a = term_acc_[c];
    double p = 0.0;
#pragma omp parallel for num_threads(n_threads_) schedule(static) reduction(+ : p)
    for (long i = 0; i < n; ++i) {
      if (a[i].x() == 0.0 && a[i].y() == 0.0) continue;
      p += mass_[i] * a[i].dot(v_full(i));
    }
    power_[kinetic[c]] = p;
  }
  if (params_.energy_terms) {
    // The pressure between particles: its kinetic work (the full-step
    // velocity) and the internal energy it changes (continuity, at the
    // velocity the rates saw, predict_velocity) cancel pair by pair at one
    // velocity; at these two they leave m a_p . (v(n+1) - v_rates).
    const std::vector<Vec2>&ag = term_acc_[0], &av = term_acc_[1], &ai = term_acc_[2];
    const Vec2 b = body_now_;
    double p = 0.0;
#pragma omp parallel for num_threads(n_threads_) schedule(static) reduction(+ : p)
    for (long i = 0; i < n; ++i) {
      const Vec2 ap = acc_[i] - b - ag[i] - av[i] - ai[i];
      p += mass_[i] * ap.dot(v_full(i) - vel_eval_[i]);
    }
    power_[kPressureLag] = p;
  }
  for (int c = 0; c < kTerms; ++c) {
    if (c == kSurfaceHold || c == kShifting || c == kXsph) continue;
    if (redo) work_[c] -= work_step_[c];
    work_step_[c] = dt * power_[c];
    work_[c] += work_step_[c];
  }
  if (!params_.energy_terms) return;
  dissipated_.resize(pos_.size(), 0.0);
  // A redone pass has replaced the rates: take the step's again.
  if (redo)
    for (long i = 0; i < n; ++i) dissipated_[i] -= dissipation_step_[i];
  dissipation_step_.resize(pos_.size());
  for (long i = 0; i < n; ++i) {
    dissipation_step_[i] = dt * dissipation_rate_[i];
    dissipated_[i] += dissipation_step_[i];
  }
}

void FluidModel::step(double t, double dt) {
  begin_step(t, dt);
  end_step(t, dt);
}

void FluidModel::reorder_by_cell() {
  // The cells of the last neighbour search are those of the current positions.
  const std::size_t n = pos_.size();
  const std::vector<int>& cell_of = grid_.cell_index();
  std::vector<int> count(static_cast<std::size_t>(grid_.n_cells()) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++count[cell_of[i] + 1];
  for (int c = 0; c < grid_.n_cells(); ++c) count[c + 1] += count[c];
  std::vector<int> perm(n);
  for (std::size_t i = 0; i < n; ++i) perm[count[cell_of[i]]++] = static_cast<int>(i);
  auto apply = [&perm](auto& v) {
    auto copy = v;
    for (std::size_t k = 0; k < perm.size(); ++k) v[k] = copy[perm[k]];
  };
  apply(pos_);
  apply(vel_);
  apply(acc_);
  apply(xsph_);
  apply(mass_);
  apply(rho_);
  apply(drho_);
  apply(max_mu_);
  apply(ids_);
  if (!grad_L_.empty()) apply(grad_L_);
  if (!grad_M_.empty()) apply(grad_M_);
  if (!shift_grad_.empty()) apply(shift_grad_);
  if (!dissipated_.empty()) apply(dissipated_);
  if (!dissipation_rate_.empty()) apply(dissipation_rate_);
  if (!dissipation_step_.empty()) apply(dissipation_step_);
}

// ---------------------------------------------------------------------------
// Checks.

void FluidModel::fail_particle(std::size_t i, const std::string& what, double t) const {
  std::ostringstream where;
  where << "fluid particle " << i << " (id " << ids_[i] << ") at " << format_point(pos_[i]);
  throw RunError(what, where.str(), t);
}

// The first particle for which `bad(i)` holds, or n: a parallel scan, so
// that a check of every particle costs what the loops beside it cost.
template <class Bad>
std::size_t FluidModel::first_particle_where(Bad&& bad) const {
  const long n = static_cast<long>(pos_.size());
  long first = n;
#pragma omp parallel for num_threads(n_threads_) schedule(static) reduction(min : first)
  for (long i = 0; i < n; ++i)
    if (i < first && bad(static_cast<std::size_t>(i))) first = i;
  return static_cast<std::size_t>(first);
}

void FluidModel::enforce_walls(double t) {
  // A particle that overshoots a wall by less than dx within one step is
  // reflected back (position mirrored, normal velocity reversed), which is the
  // particle-level meaning of the free-slip mirror wall; its mirror image
  // could not repel it once it sits on the wall. Farther out is a RunError.
  const double tol = params_.dx;
  const double L = tank_.length, H = tank_.height;
  // Found in parallel, handled in order from the first: as a serial sweep.
  const std::size_t first = first_particle_where([&](std::size_t i) {
    return !std::isfinite(pos_[i].x()) || !std::isfinite(pos_[i].y()) || !tank_.contains(pos_[i]);
  });
  for (std::size_t i = first; i < pos_.size(); ++i) {
    Vec2& p = pos_[i];
    Vec2& v = vel_[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) fail_particle(i, "position is not finite", t);
    if (tank_.contains(p)) continue;
    if (p.x() < 0.0 && p.x() > -tol) p.x() = -p.x(), v.x() = -v.x(), ++n_reflections_;
    if (p.x() > L && p.x() < L + tol) p.x() = 2.0 * L - p.x(), v.x() = -v.x(), ++n_reflections_;
    if (p.y() < 0.0 && p.y() > -tol) p.y() = -p.y(), v.y() = -v.y(), ++n_reflections_;
    if (p.y() > H && p.y() < H + tol) p.y() = 2.0 * H - p.y(), v.y() = -v.y(), ++n_reflections_;
    if (!tank_.contains(p)) {
      std::ostringstream s;
      s << "particle left the tank [0, " << tank_.length << "] x [0, " << tank_.height << "] m";
      fail_particle(i, s.str(), t);
    }
  }
}

void FluidModel::check_state(double t) const {
  const double lo = params_.density_min_ratio * params_.density, hi = params_.density_max_ratio * params_.density;
  const std::size_t first = first_particle_where([&](std::size_t i) {
    return !std::isfinite(vel_[i].x()) || !std::isfinite(vel_[i].y()) || !(rho_[i] >= lo && rho_[i] <= hi);
  });
  for (std::size_t i = first; i < pos_.size(); ++i) {
    if (!std::isfinite(vel_[i].x()) || !std::isfinite(vel_[i].y())) fail_particle(i, "velocity is not finite", t);
    if (!(rho_[i] >= lo && rho_[i] <= hi)) {
      std::ostringstream s;
      s << "density " << rho_[i] << " kg/m^3 outside the sane range [" << lo << ", " << hi << "]";
      fail_particle(i, s.str(), t);
    }
  }
}

// ---------------------------------------------------------------------------
// Time-step limits.

StepLimits FluidModel::step_limits() const {
  // Accelerations and mu_ij are those of the last force pass; speeds and
  // densities the current ones.
  double v2_max = 0.0, rho_max = params_.density;
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    v2_max = std::max(v2_max, vel_[i].squaredNorm());
    rho_max = std::max(rho_max, rho_[i]);
  }
  const double h = kernel_.h;
  const double c_max = eos_.sound_speed(rho_max);
  StepLimits lim;
  lim.cfl = params_.cfl * h / (c_max + std::max(std::sqrt(v2_max), mu_max_));
  lim.force = a_max_ > 0.0 ? params_.cfl * std::sqrt(h / a_max_) : std::numeric_limits<double>::infinity();
  lim.viscous = params_.viscosity.model == ViscosityParams::Model::laminar
                    ? 0.125 * h * h / params_.viscosity.nu
                    : std::numeric_limits<double>::infinity();
  return lim;
}

double FluidModel::stable_dt() const { return step_limits().min(); }

}  // namespace seiche::fluid
