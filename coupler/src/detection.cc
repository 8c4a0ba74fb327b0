// Invader detection: grid broad phase, swept narrow phase (detection.h).
#include "seiche/coupler/detection.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>

#include <omp.h>

#include "seiche/core/shares.h"
#include "seiche/coupler/geometry.h"

namespace seiche::coupling {

namespace {

struct Box {
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  void add(const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void inflate(double d) {
    lo.array() -= d;
    hi.array() += d;
  }
  bool overlaps(const Box& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
  bool contains(const Vec2& p) const {
    return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
  }
};

// Node positions of one structure, read once per detection (the virtual
// position() calls would otherwise be made once per pair test).
struct StructureCache {
  std::vector<Vec2> x_old, x_new;
  std::vector<std::pair<int, int>> edges;
  Box swept;  // all edges, old and trial, inflated by the tolerance
  Box trial;  // trial boundary, inflated by the tolerance

  void read(const Structure& s, double tol) {
    const std::size_t n = s.n_boundary_nodes();
    x_old.resize(n);
    x_new.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      x_old[k] = s.position_old(static_cast<int>(k));
      x_new[k] = s.position(static_cast<int>(k));
    }
    edges.clear();
    swept = Box{};
    trial = Box{};
    for (const auto& e : s.boundary_edges()) {
      edges.emplace_back(e.a, e.b);
      for (int v : {e.a, e.b}) {
        swept.add(x_old[v]);
        swept.add(x_new[v]);
        trial.add(x_new[v]);
      }
    }
    swept.inflate(tol);
    trial.inflate(tol);
  }
  Box edge_box(int e, double tol) const {
    Box b;
    for (int v : {edges[e].first, edges[e].second}) {
      b.add(x_old[v]);
      b.add(x_new[v]);
    }
    b.inflate(tol);
    return b;
  }
};

// The candidate currently chosen for one particle.
struct Best {
  bool found = false;
  double s = 0.0;
  double speed = 0.0;
  int structure = 0;
  int edge = 0;
  // True if (s, speed, edge) of a crossing beats the current choice (header rule).
  bool beaten_by(double s2, double speed2, int structure2, int edge2) const {
    if (!found) return true;
    constexpr double s_tie = 1e-12;  // the two edges at a vertex give s up to rounding
    if (s2 < s - s_tie) return true;
    if (s2 > s + s_tie) return false;
    if (speed2 != speed) return speed2 > speed;
    if (structure2 != structure) return structure2 < structure;
    return edge2 < edge;
  }
};

// Swept tests of one particle against the listed edges of one structure.
template <class EdgeRange>
void narrow_phase(const Vec2& p0, const Vec2& p1, int si, const StructureCache& sc,
                  const EdgeRange& edge_ids, double tol, Best& best, std::size_t& n_tests) {
  for (int e : edge_ids) {
    const auto [a, b] = sc.edges[e];
    ++n_tests;
    auto c = swept_point_edge(p0, p1, sc.x_old[a], sc.x_new[a], sc.x_old[b], sc.x_new[b], tol);
    if (c && best.beaten_by(c->s, c->approach_speed, si, e)) {
      best.found = true;
      best.s = c->s;
      best.speed = c->approach_speed;
      best.structure = si;
      best.edge = e;
    }
  }
}

// Nearest edge of a structure to p at the trial state (for a particle found
// inside without a crossing).
int nearest_edge(const Vec2& p, const StructureCache& sc) {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < sc.edges.size(); ++e) {
    const auto [a, b] = sc.edges[e];
    const double d = point_edge_projection(p, sc.x_new[a], sc.x_new[b]).distance;
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(e);
    }
  }
  return best;
}

Contact make_contact(std::size_t i, const Vec2& p1, int si, int e, double s,
                     const StructureCache& sc) {
  Contact c;
  c.particle = i;
  c.structure = si;
  c.edge = e;
  c.node_a = sc.edges[e].first;
  c.node_b = sc.edges[e].second;
  const Overlap o = overlap(p1, sc.x_new[c.node_a], sc.x_new[c.node_b]);
  c.eta = o.eta;
  c.normal = o.normal;
  c.depth = o.depth;
  c.s = s;
  return c;
}

// Final choice for one particle, given the best crossing and the structures
// whose closed boundary contains the trial position.
template <class InsideTest>
bool choose_contact(std::size_t i, const Vec2& p1, const std::vector<StructureCache>& caches,
                    const Best& best, InsideTest inside, Contact& out) {
  if (best.found) {
    out = make_contact(i, p1, best.structure, best.edge, best.s, caches[best.structure]);
    return true;
  }
  for (std::size_t si = 0; si < caches.size(); ++si) {
    if (inside(si)) {
      out = make_contact(i, p1, static_cast<int>(si), nearest_edge(p1, caches[si]), 2.0,
                         caches[si]);
      return true;
    }
  }
  return false;
}

}  // namespace

struct ContactDetector::Grid {
  Vec2 origin{0.0, 0.0};
  double cell = 1.0;
  int nx = 1, ny = 1;
  std::vector<int> start;  // CSR: edges of cell k are ids[start[k] .. start[k+1])
  std::vector<int> ids;

  // The cell holding point p, clamped to the grid.
  void cell_of(const Vec2& p, int& i, int& j) const {
    auto clampi = [](double v, int n) { return std::clamp(static_cast<int>(std::floor(v)), 0, n - 1); };
    i = clampi((p.x() - origin.x()) / cell, nx);
    j = clampi((p.y() - origin.y()) / cell, ny);
  }

  void cell_range(const Box& b, int& i0, int& i1, int& j0, int& j1) const {
    cell_of(b.lo, i0, j0);
    cell_of(b.hi, i1, j1);
  }

  void build(const StructureCache& sc, double tol) {
    const std::size_t n_edges = sc.edges.size();
    double mean_len = 0.0;
    for (const auto& [a, b] : sc.edges) mean_len += (sc.x_new[b] - sc.x_new[a]).norm();
    mean_len /= std::max<std::size_t>(1, n_edges);
    const Vec2 extent = sc.swept.hi - sc.swept.lo;
    // Cells about one edge long, but never more than 1024 per direction.
    cell = std::max({mean_len, extent.x() / 1024.0, extent.y() / 1024.0, 1e-9});
    origin = sc.swept.lo;
    nx = std::max(1, static_cast<int>(std::ceil(extent.x() / cell)));
    ny = std::max(1, static_cast<int>(std::ceil(extent.y() / cell)));
    start.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
    int i0, i1, j0, j1;
    for (std::size_t e = 0; e < n_edges; ++e) {
      cell_range(sc.edge_box(static_cast<int>(e), tol), i0, i1, j0, j1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) ++start[static_cast<std::size_t>(j) * nx + i + 1];
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    ids.assign(start.back(), 0);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t e = 0; e < n_edges; ++e) {
      cell_range(sc.edge_box(static_cast<int>(e), tol), i0, i1, j0, j1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) ids[fill[static_cast<std::size_t>(j) * nx + i]++] = static_cast<int>(e);
    }
  }

  // Whether p lies inside the trial boundary: the winding number of
  // point_in_boundary over the edges listed in p's row from p's cell to the
  // right. An edge that crosses the ray from p towards +x meets it at a point
  // of its box, in that row and at a column not left of p's, so it is listed
  // there; every other edge gives 0. `stamps` (per edge, the last p that
  // counted it) keeps an edge listed in several cells from counting twice.
  bool inside(const Vec2& p, const StructureCache& sc, std::vector<int>& stamps, int stamp) const {
    int i0, j0;
    cell_of(p, i0, j0);
    int winding = 0;
    const std::size_t row = static_cast<std::size_t>(j0) * nx;
    for (int ci = i0; ci < nx; ++ci)
      for (int q = start[row + ci]; q < start[row + ci + 1]; ++q) {
        const int e = ids[q];
        if (stamps[e] == stamp) continue;
        stamps[e] = stamp;
        winding += winding_crossing(p, sc.x_new[sc.edges[e].first], sc.x_new[sc.edges[e].second]);
      }
    return winding != 0;
  }
};

void ContactDetector::detect(const std::vector<const Structure*>& structures,
                             const ParticleSystem& particles, std::vector<Contact>& contacts) {
  contacts.clear();
  stats_ = DetectionStats{};
  const double tol = options_.tolerance;
  std::vector<StructureCache> caches(structures.size());
  std::vector<Grid> grids(structures.size());
  for (std::size_t si = 0; si < structures.size(); ++si) {
    caches[si].read(*structures[si], tol);
    grids[si].build(caches[si], tol);
  }
  const auto& x0 = particles.positions_old();
  const auto& x1 = particles.positions();
  // One particle's contact, if any, into `out`; `stamps` and `candidates`
  // are its share's buffers.
  auto detect_particle = [&](std::size_t i, std::vector<std::vector<int>>& stamps,
                             std::vector<std::vector<int>>& inside_stamps, std::vector<int>& candidates,
                             DetectionStats& stats, std::vector<Contact>& out) {
    Box path;
    path.add(x0[i]);
    path.add(x1[i]);
    path.inflate(tol);
    Best best;
    bool in_any_box = false;
    for (std::size_t si = 0; si < caches.size(); ++si) {
      const StructureCache& sc = caches[si];
      if (!sc.swept.overlaps(path)) continue;
      in_any_box = true;
      const Grid& g = grids[si];
      int i0, i1, j0, j1;
      g.cell_range(path, i0, i1, j0, j1);
      candidates.clear();
      for (int j = j0; j <= j1; ++j) {
        for (int ci = i0; ci <= i1; ++ci) {
          const std::size_t k = static_cast<std::size_t>(j) * g.nx + ci;
          for (int q = g.start[k]; q < g.start[k + 1]; ++q) {
            const int e = g.ids[q];
            if (stamps[si][e] == static_cast<int>(i)) continue;  // already listed from another cell
            stamps[si][e] = static_cast<int>(i);
            candidates.push_back(e);
          }
        }
      }
      narrow_phase(x0[i], x1[i], static_cast<int>(si), sc, candidates, tol, best, stats.n_pair_tests);
    }
    if (!in_any_box) return;
    ++stats.n_in_boxes;
    Contact c;
    auto inside = [&](std::size_t si) {
      const StructureCache& sc = caches[si];
      return sc.trial.contains(x1[i]) && grids[si].inside(x1[i], sc, inside_stamps[si], static_cast<int>(i));
    };
    if (choose_contact(i, x1[i], caches, best, inside, c)) out.push_back(c);
  };
  // The particles in parallel: share t is the t-th of n_shares equal index
  // ranges, so the shares' contacts joined in share order are in particle
  // order, and equal to a serial sweep's. A share stops at its first error
  // (a check in the geometry), and the first share's error is thrown after
  // the parallel region: the one a serial sweep would throw.
  const int n_shares = std::max(1, particles.n_threads());
  std::vector<std::vector<Contact>> found(static_cast<std::size_t>(n_shares));
  std::vector<DetectionStats> counts(static_cast<std::size_t>(n_shares));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n_shares));
  const std::size_t n = x1.size();
#pragma omp parallel num_threads(n_shares) if (n_shares > 1)
  {
    std::vector<std::vector<int>> stamps(structures.size());  // the last particle that listed each edge
    for (std::size_t si = 0; si < structures.size(); ++si) stamps[si].assign(caches[si].edges.size(), -1);
    std::vector<std::vector<int>> inside_stamps(stamps);  // the same for the inside test
    std::vector<int> candidates;
    for_own_shares(omp_get_thread_num(), omp_get_num_threads(), n_shares, [&](int t) {
      const std::size_t share = static_cast<std::size_t>(t);
      DetectionStats stats;  // summed here, stored once: no shared cache line written per test
      try {
        const IndexRange r = share_of(n, t, n_shares);
        for (std::size_t i = r.begin; i < r.end; ++i) detect_particle(i, stamps, inside_stamps, candidates, stats, found[share]);
      } catch (...) {
        errors[share] = std::current_exception();
      }
      counts[share] = stats;
    });
  }
  for (std::size_t t = 0; t < found.size(); ++t) {
    if (errors[t]) std::rethrow_exception(errors[t]);
    contacts.insert(contacts.end(), found[t].begin(), found[t].end());
    stats_.n_in_boxes += counts[t].n_in_boxes;
    stats_.n_pair_tests += counts[t].n_pair_tests;
  }
}

std::vector<Contact> detect_brute_force(const std::vector<const Structure*>& structures,
                                        const ParticleSystem& particles,
                                        DetectionOptions options) {
  std::vector<Contact> contacts;
  std::vector<StructureCache> caches(structures.size());
  std::vector<std::vector<int>> all_edges(structures.size());
  for (std::size_t si = 0; si < structures.size(); ++si) {
    caches[si].read(*structures[si], options.tolerance);
    all_edges[si].resize(caches[si].edges.size());
    std::iota(all_edges[si].begin(), all_edges[si].end(), 0);
  }
  const auto& x0 = particles.positions_old();
  const auto& x1 = particles.positions();
  std::size_t n_tests = 0;
  for (std::size_t i = 0; i < x1.size(); ++i) {
    Best best;
    for (std::size_t si = 0; si < caches.size(); ++si)
      narrow_phase(x0[i], x1[i], static_cast<int>(si), caches[si], all_edges[si],
                   options.tolerance, best, n_tests);
    Contact c;
    auto inside = [&](std::size_t si) {
      return point_in_boundary(x1[i], caches[si].x_new, caches[si].edges);
    };
    if (choose_contact(i, x1[i], caches, best, inside, c)) contacts.push_back(c);
  }
  return contacts;
}

}  // namespace seiche::coupling
