// Cell-linked list on a fixed rectangle. With cells of side >= radius / reach,
// all neighbours within `radius` of a point lie in the (2 reach + 1)^2 block
// of cells around its own. reach = 1 (cells of the kernel support 2h, 3 x 3
// block) is the classic list; the solver uses reach = 2 (cells of h, 5 x 5
// block): 25 h^2 of candidates instead of 36 h^2, 30 % fewer pair tests.
//
// `build()` bins points by a counting sort (O(n), no allocation once the
// buffers have grown): `order()` lists point indices cell by cell (row-major,
// x fastest), `cell_begin(c) .. cell_begin(c + 1)` is cell c's slice of it.
// Because cells of one row are adjacent in `order()`, the cells
// (cx - reach .. cx + reach, cy') form one contiguous slice; `row_slice()` returns it.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "seiche/core/types.h"

namespace seiche::fluid {

class CellGrid {
 public:
  CellGrid() = default;
  /// Grid covering [lo, hi] with square cells of side >= cell_size (m); a
  /// block spans `reach` cells on each side of a point's own cell.
  CellGrid(const Vec2& lo, const Vec2& hi, double cell_size, int reach = 1);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int n_cells() const { return nx_ * ny_; }
  double cell_size() const { return cell_; }
  /// Cells on each side of a point's cell that its block spans.
  int reach() const { return reach_; }
  const Vec2& lower() const { return lo_; }

  /// Cell coordinates of a point, clamped to the grid.
  int cell_x(double x) const {
    int c = static_cast<int>(std::floor((x - lo_.x()) * inv_cell_));
    return c < 0 ? 0 : (c >= nx_ ? nx_ - 1 : c);
  }
  int cell_y(double y) const {
    int c = static_cast<int>(std::floor((y - lo_.y()) * inv_cell_));
    return c < 0 ? 0 : (c >= ny_ ? ny_ - 1 : c);
  }
  int cell_of(double x, double y) const { return cell_y(y) * nx_ + cell_x(x); }

  /// Bin n points given by coordinate arrays x[i], y[i] (their cells found on `threads` threads).
  void build(const double* x, const double* y, std::size_t n, int threads = 1);

  const std::vector<int>& order() const { return order_; }
  /// Cell index of each point of the last build.
  const std::vector<int>& cell_index() const { return cell_of_point_; }
  int cell_begin(int c) const { return start_[c]; }

  /// Slice [begin, end) of order() holding cells (cx - reach .. cx + reach, cy), clipped to the grid.
  void row_slice(int cx, int cy, int& begin, int& end) const {
    const int x0 = cx > reach_ ? cx - reach_ : 0;
    const int x1 = cx + reach_ < nx_ ? cx + reach_ : nx_ - 1;
    begin = start_[cy * nx_ + x0];
    end = start_[cy * nx_ + x1 + 1];
  }

  /// Rows cy - reach .. cy + reach of the block around row cy, clipped to the grid.
  void block_rows(int cy, int& y0, int& y1) const {
    y0 = cy > reach_ ? cy - reach_ : 0;
    y1 = cy + reach_ < ny_ ? cy + reach_ : ny_ - 1;
  }

  /// Calls f(k) for every slot k of order() in the block of cells around (cx, cy).
  template <class F>
  void for_each_in_block(int cx, int cy, F&& f) const {
    int y0 = 0, y1 = 0;
    block_rows(cy, y0, y1);
    for (int row = y0; row <= y1; ++row) {
      int b = 0, e = 0;
      row_slice(cx, row, b, e);
      for (int k = b; k < e; ++k) f(k);
    }
  }

  /// Indices j != i of all points with |p_j - p_i| < radius, using the grid
  /// (radius <= reach * cell_size). For tests and diagnostics; the solver loops inline.
  void neighbours(const double* x, const double* y, std::size_t i, double radius, std::vector<int>& out) const;

 private:
  Vec2 lo_{0.0, 0.0};
  double cell_ = 1.0;
  double inv_cell_ = 1.0;
  int reach_ = 1;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<int> start_;  // n_cells + 1
  std::vector<int> order_;
  std::vector<int> cell_of_point_;
  std::vector<int> fill_;  // counting-sort cursor per cell
};

/// O(n^2) reference for the tests: indices j != i with |p_j - p_i| < radius.
void brute_force_neighbours(const double* x, const double* y, std::size_t n, std::size_t i, double radius,
                            std::vector<int>& out);

}  // namespace seiche::fluid
