#include "seiche/fluid/cell_grid.h"

#include <algorithm>

#include "seiche/core/errors.h"

namespace seiche::fluid {

CellGrid::CellGrid(const Vec2& lo, const Vec2& hi, double cell_size, int reach)
    : lo_(lo), cell_(cell_size), reach_(reach) {
  SEICHE_CHECK(cell_size > 0.0 && reach >= 1 && hi.x() > lo.x() && hi.y() > lo.y(), "bad cell grid");
  inv_cell_ = 1.0 / cell_;
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) * inv_cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) * inv_cell_)));
  start_.assign(static_cast<std::size_t>(n_cells()) + 1, 0);
}

void CellGrid::build(const double* x, const double* y, std::size_t n, int threads) {
  cell_of_point_.resize(n);
  order_.resize(n);
  std::fill(start_.begin(), start_.end(), 0);
  // The cells in parallel; the counts, then the placement, in serial
  // sweeps (a counting sort split by threads was slower at these sizes).
  const long n_points = static_cast<long>(n);
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1)
  for (long i = 0; i < n_points; ++i) cell_of_point_[i] = cell_of(x[i], y[i]);
  for (std::size_t i = 0; i < n; ++i) ++start_[cell_of_point_[i] + 1];
  for (int c = 0; c < n_cells(); ++c) start_[c + 1] += start_[c];
  // Stable placement (points keep their relative order inside a cell), so the
  // neighbour order, and with it every floating-point sum, is reproducible.
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill_[cell_of_point_[i]]++] = static_cast<int>(i);
}

void CellGrid::neighbours(const double* x, const double* y, std::size_t i, double radius,
                          std::vector<int>& out) const {
  out.clear();
  const int cx = cell_x(x[i]);
  const int cy = cell_y(y[i]);
  const double r2 = radius * radius;
  for_each_in_block(cx, cy, [&](int k) {
    const int j = order_[k];
    if (static_cast<std::size_t>(j) == i) return;
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    if (dx * dx + dy * dy < r2) out.push_back(j);
  });
}

void brute_force_neighbours(const double* x, const double* y, std::size_t n, std::size_t i, double radius,
                            std::vector<int>& out) {
  out.clear();
  const double r2 = radius * radius;
  for (std::size_t j = 0; j < n; ++j) {
    if (j == i) continue;
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    if (dx * dx + dy * dy < r2) out.push_back(static_cast<int>(j));
  }
}

}  // namespace seiche::fluid
