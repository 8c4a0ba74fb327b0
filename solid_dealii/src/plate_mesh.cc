// The deal.II part of the plate: mesh, DoFHandler, FE_Q^2, Gauss quadrature
// and the clamped-edge constraints. In total-Lagrangian form the reference
// shape-function gradients and JxW never change, so they are evaluated here
// once and stored in flat arrays; every later step assembles with plain
// arithmetic instead of FEValues::reinit (the per-step budget is 0.2 ms).
#include <deal.II/base/function.h>
#include <deal.II/base/point.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>

#include "plate_impl.h"
#include "seiche/core/errors.h"

namespace seiche::solid {

namespace {

// Position along the outline, counter-clockwise from the lower-left corner.
double perimeter_parameter(const Vec2& p, double x0, double y0, double w, double h, double tol) {
  const double x = p.x() - x0, y = p.y() - y0;
  if (std::abs(y) < tol && x < w - tol) return x;                 // bottom, left to right
  if (std::abs(x - w) < tol && y < h - tol) return w + y;         // right, upwards
  if (std::abs(y - h) < tol && x > tol) return w + h + (w - x);   // top, right to left
  return 2.0 * w + h + (h - y);                                   // left, downwards
}

}  // namespace

void PlateSystem::Impl::build_mesh() {
  using namespace dealii;
  const double w = plate.thickness, h = plate.height;
  const double x0 = plate.base_center.x() - 0.5 * w, y0 = plate.base_center.y();
  const double tol = 1e-9 * std::max(w, h);

  Triangulation<2> tria;
  // colorize: boundary ids 0 left, 1 right, 2 bottom, 3 top (= PlateEdge).
  GridGenerator::subdivided_hyper_rectangle(
      tria, {static_cast<unsigned>(plate.n_thickness), static_cast<unsigned>(plate.n_height)},
      Point<2>(x0, y0), Point<2>(x0 + w, y0 + h), true);
  FESystem<2> fe(FE_Q<2>(plate.degree), 2);
  DoFHandler<2> dof_handler(tria);
  dof_handler.distribute_dofs(fe);
  // Bandwidth reduction for the direct solver (Eigen's LDLT adds AMD on top).
  DoFRenumbering::Cuthill_McKee(dof_handler);

  AffineConstraints<double> constraints;
  for (int e = 0; e < 4; ++e)
    if (plate.clamped[e])
      VectorTools::interpolate_boundary_values(dof_handler, static_cast<types::boundary_id>(e),
                                               Functions::ZeroFunction<2>(2), constraints);
  constraints.close();

  const unsigned n_dofs = dof_handler.n_dofs();
  std::vector<int> eq_of_dof(n_dofs, -1);
  n_eq = 0;
  for (unsigned d = 0; d < n_dofs; ++d)
    if (!constraints.is_constrained(d)) eq_of_dof[d] = n_eq++;

  std::vector<Point<2>> support(n_dofs);
  DoFTools::map_dofs_to_support_points(MappingQ1<2>(), dof_handler, support);

  n_cells = static_cast<int>(tria.n_active_cells());
  n_cell_dofs = static_cast<int>(fe.n_dofs_per_cell());
  n_cell_nodes = n_cell_dofs / 2;
  const QGauss<2> quadrature(plate.degree + 1);
  n_qp = static_cast<int>(quadrature.size());
  FEValues<2> fe_values(fe, quadrature, update_values | update_gradients | update_JxW_values);
  const QGauss<1> face_quadrature(plate.degree + 1);
  FEFaceValues<2> face_values(fe, face_quadrature, update_values | update_JxW_values);

  cell_node.assign(n_cells * n_cell_nodes, -1);
  cell_eq.assign(n_cells * n_cell_dofs, -1);
  qp_jxw.assign(n_cells * n_qp, 0.0);
  qp_n.assign(n_cells * n_qp * n_cell_nodes, 0.0);
  qp_dn.assign(n_cells * n_qp * n_cell_nodes * 2, 0.0);
  cell_center.resize(n_cells);
  cell_vertices.resize(n_cells);
  std::vector<int> node_of_dof(n_dofs, -1);
  node_ref.clear();
  node_eq.clear();

  f_traction = Vec::Zero(n_eq);
  f_tip_x = Vec::Zero(n_eq);
  f_tip_y = Vec::Zero(n_eq);
  // The tip edge (PlateParams::tip_edge) carries the tip load.
  const int tip_edge = static_cast<int>(plate.tip_edge);
  const bool tip_edge_vertical = plate.tip_edge == PlateEdge::left || plate.tip_edge == PlateEdge::right;
  const double tip_edge_length = tip_edge_vertical ? h : w;

  std::vector<types::global_dof_index> dofs(n_cell_dofs);
  int c = 0;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    cell->get_dof_indices(dofs);
    fe_values.reinit(cell);
    cell_center[c] = Vec2(cell->center()[0], cell->center()[1]);
    for (int b = 0; b < n_cell_nodes; ++b) {
      const unsigned ix = fe.component_to_system_index(0, b);
      const unsigned iy = fe.component_to_system_index(1, b);
      const auto dx = dofs[ix], dy = dofs[iy];
      if (node_of_dof[dx] < 0) {
        node_of_dof[dx] = node_of_dof[dy] = static_cast<int>(node_ref.size());
        node_ref.emplace_back(support[dx][0], support[dx][1]);
        node_eq.push_back({eq_of_dof[dx], eq_of_dof[dy]});
      }
      cell_node[c * n_cell_nodes + b] = node_of_dof[dx];
      cell_eq[c * n_cell_dofs + 2 * b] = eq_of_dof[dx];
      cell_eq[c * n_cell_dofs + 2 * b + 1] = eq_of_dof[dy];
      for (int q = 0; q < n_qp; ++q) {
        const int base = (c * n_qp + q) * n_cell_nodes + b;
        qp_n[base] = fe_values.shape_value(ix, q);
        const auto g = fe_values.shape_grad(ix, q);
        qp_dn[2 * base] = g[0];
        qp_dn[2 * base + 1] = g[1];
      }
    }
    for (int q = 0; q < n_qp; ++q) qp_jxw[c * n_qp + q] = fe_values.JxW(q);
    // FE_Q numbers its vertex functions first, in deal.II's vertex order
    // (0 lower-left, 1 lower-right, 2 upper-left, 3 upper-right).
    cell_vertices[c] = {cell_node[c * n_cell_nodes + 0], cell_node[c * n_cell_nodes + 1],
                        cell_node[c * n_cell_nodes + 3], cell_node[c * n_cell_nodes + 2]};

    for (unsigned f = 0; f < GeometryInfo<2>::faces_per_cell; ++f) {
      if (!cell->face(f)->at_boundary()) continue;
      const int edge = static_cast<int>(cell->face(f)->boundary_id());
      Vec2 traction = Vec2::Zero();
      for (const auto& tr : plate.tractions)
        if (static_cast<int>(tr.edge) == edge) traction += tr.traction;
      const bool on_tip_edge = (edge == tip_edge);
      if (traction.squaredNorm() == 0.0 && !on_tip_edge) continue;
      face_values.reinit(cell, f);
      for (unsigned q = 0; q < face_quadrature.size(); ++q)
        for (int i = 0; i < n_cell_dofs; ++i) {
          const auto ci = fe.system_to_component_index(i);
          const int e = eq_of_dof[dofs[i]];
          if (e < 0) continue;
          const double nw = face_values.shape_value(i, q) * face_values.JxW(q);
          f_traction[e] += nw * traction[ci.first];
          if (on_tip_edge) (ci.first == 0 ? f_tip_x : f_tip_y)[e] += nw / tip_edge_length;
        }
    }
    ++c;
  }
  n_nodes = static_cast<int>(node_ref.size());

  // Monitors: the cell around each point (the reference shape, so the cell
  // and the shape values are found once), and there each cell node's shape
  // value and gradient, as FEValues gives them at a one-point quadrature.
  monitor_points.clear();
  for (const PlateMonitor& mon : plate.monitors) {
    const Point<2> p(std::clamp(mon.at.x(), x0, x0 + w), std::clamp(mon.at.y(), y0, y0 + h));
    const auto found = GridTools::find_active_cell_around_point(MappingQ1<2>(), dof_handler, p);
    const Quadrature<2> at(found.second);
    FEValues<2> point_values(fe, at, update_values | update_gradients);
    point_values.reinit(found.first);
    MonitorPoint mp;
    mp.cell = static_cast<int>(found.first->active_cell_index());
    mp.n.resize(n_cell_nodes);
    mp.dn.resize(2 * n_cell_nodes);
    for (int b = 0; b < n_cell_nodes; ++b) {
      const unsigned ix = fe.component_to_system_index(0, b);
      mp.n[b] = point_values.shape_value(ix, 0);
      const auto g = point_values.shape_grad(ix, 0);
      mp.dn[2 * b] = g[0];
      mp.dn[2 * b + 1] = g[1];
    }
    monitor_points.push_back(std::move(mp));
  }

  // Snapshot points: the distinct corner nodes.
  node_to_vertex.assign(n_nodes, -1);
  vertex_nodes.clear();
  for (const auto& q : cell_vertices)
    for (int nd : q)
      if (node_to_vertex[nd] < 0) {
        node_to_vertex[nd] = static_cast<int>(vertex_nodes.size());
        vertex_nodes.push_back(nd);
      }

  // Boundary nodes counter-clockwise; consecutive ones form the edges (for
  // degree 2 an element side is two straight edges through its mid node).
  std::vector<std::pair<double, int>> outline;
  for (int nd = 0; nd < n_nodes; ++nd) {
    const Vec2 p = node_ref[nd] - Vec2(x0, y0);
    if (std::abs(p.x()) < tol || std::abs(p.x() - w) < tol || std::abs(p.y()) < tol ||
        std::abs(p.y() - h) < tol)
      outline.emplace_back(perimeter_parameter(node_ref[nd], x0, y0, w, h, tol), nd);
  }
  std::sort(outline.begin(), outline.end());
  boundary_nodes.clear();
  for (const auto& o : outline) boundary_nodes.push_back(o.second);
  boundary_edges.clear();
  const int nb = static_cast<int>(boundary_nodes.size());
  for (int i = 0; i < nb; ++i) boundary_edges.push_back({i, (i + 1) % nb});

  // The tip: the middle of the tip edge, as a weighted pair of the nodes on
  // that edge either side of it (along the edge: x for the top and bottom,
  // y for the sides).
  const Vec2 mid[4] = {{x0, y0 + 0.5 * h}, {x0 + w, y0 + 0.5 * h}, {x0 + 0.5 * w, y0}, {x0 + 0.5 * w, y0 + h}};
  tip_ref = mid[tip_edge];
  const int along = tip_edge_vertical ? 1 : 0, across = 1 - along;
  int left = -1, right = -1;
  double best_l = 1e300, best_r = 1e300;
  for (int nd = 0; nd < n_nodes; ++nd) {
    if (std::abs(node_ref[nd][across] - tip_ref[across]) > tol) continue;
    const double dx = node_ref[nd][along] - tip_ref[along];
    if (dx <= tol && -dx < best_l) { best_l = -dx; left = nd; }
    if (dx >= -tol && dx < best_r) { best_r = dx; right = nd; }
  }
  SEICHE_CHECK(left >= 0 || right >= 0, "no mesh node on the plate's tip edge");
  tip.clear();
  if (left == right || right < 0) {
    tip.emplace_back(left, 1.0);
  } else if (left < 0) {
    tip.emplace_back(right, 1.0);
  } else {
    const double s = best_l / (best_l + best_r);
    tip.emplace_back(left, 1.0 - s);
    tip.emplace_back(right, s);
  }
  tip_ref = Vec2::Zero();
  for (const auto& [nd, wt] : tip) tip_ref += wt * node_ref[nd];

  // One sparsity pattern for M, K0, K_T and K_eff, and per cell the position
  // of each local entry in the value array (assembly is then a scatter-add).
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<size_t>(n_cells) * n_cell_dofs * n_cell_dofs);
  for (int cc = 0; cc < n_cells; ++cc)
    for (int k = 0; k < n_cell_dofs; ++k)
      for (int l = 0; l < n_cell_dofs; ++l) {
        const int ek = cell_eq[cc * n_cell_dofs + k], el = cell_eq[cc * n_cell_dofs + l];
        if (ek >= 0 && el >= 0) trip.emplace_back(ek, el, 1.0);
      }
  M.resize(n_eq, n_eq);
  M.setFromTriplets(trip.begin(), trip.end());
  M.makeCompressed();
  for (int i = 0; i < M.nonZeros(); ++i) M.valuePtr()[i] = 0.0;
  cell_pos.assign(static_cast<size_t>(n_cells) * n_cell_dofs * n_cell_dofs, -1);
  for (int cc = 0; cc < n_cells; ++cc)
    for (int k = 0; k < n_cell_dofs; ++k)
      for (int l = 0; l < n_cell_dofs; ++l) {
        const int ek = cell_eq[cc * n_cell_dofs + k], el = cell_eq[cc * n_cell_dofs + l];
        if (ek < 0 || el < 0) continue;
        const int* begin = M.innerIndexPtr() + M.outerIndexPtr()[el];
        const int* end = M.innerIndexPtr() + M.outerIndexPtr()[el + 1];
        const int* it = std::lower_bound(begin, end, ek);
        cell_pos[(static_cast<size_t>(cc) * n_cell_dofs + k) * n_cell_dofs + l] =
            static_cast<int>(it - M.innerIndexPtr());
      }
}

}  // namespace seiche::solid
