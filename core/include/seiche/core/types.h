// Small shared types: 2D vectors (Eigen), plain field snapshots that any
// module can fill and the output layer writes to HDF5 + XDMF.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace seiche {

using Vec2 = Eigen::Vector2d;

/// One field on points or cells: n_components values per entry, row-major.
struct Field {
  std::string name;
  std::string units;
  int n_components = 1;
  std::vector<double> data;  // size = n_entries * n_components
};

/// A snapshot of a mesh (quadrilaterals, 4 or 9 nodes are written as their
/// 4 corner nodes) or of a particle set (no cells: written as polyvertex).
struct Snapshot {
  std::string name;                          // "plate", "particles", ...
  std::vector<std::array<double, 2>> points;  // current (deformed) positions, m
  std::vector<std::array<int, 4>> quads;      // empty for particles
  std::vector<Field> point_fields;
  std::vector<Field> cell_fields;
};

}  // namespace seiche
