#include "coupled_builder.h"

#include "seiche/coupler/coupled_model.h"
#include "seiche/core/geometry.h"
#include "seiche/fluid/fluid_model.h"
#include "solid_solvers.h"

namespace seiche::app {

namespace {

// The closed outline of a structure, in boundary-edge order (counter-clockwise):
// where it starts, or undeformed for coupling.bend_in.
std::vector<Vec2> outline(const coupling::Structure& s, bool undeformed) {
  std::vector<Vec2> polygon;
  for (const auto& e : s.boundary_edges())
    polygon.push_back(undeformed ? s.undeformed_position(e.a) : s.position(e.a));
  return polygon;
}

}  // namespace

std::shared_ptr<Model> build_coupled(const ConfigNode* solid, const ConfigNode* fluid, const ConfigNode* coupling,
                                     const SceneCommon& common, bool plate_outlines) {
  const coupling::CouplingParams params =
      coupling ? coupling::CouplingParams::read(*coupling, common.tank) : coupling::CouplingParams{};
  std::vector<coupling::StructurePart> parts;
  std::vector<std::vector<Vec2>> polygons;   // the lattice is cut to these
  std::vector<std::vector<Vec2>> bent_from;  // coupling.bend_in: where the plates start (they bend in from polygons)
  if (solid) {
    for (auto& part : solid_solver(*solid).structures(*solid, common)) {
      polygons.push_back(outline(*part.structure, params.bend_in));
      if (params.bend_in) bent_from.push_back(outline(*part.structure, false));
      parts.push_back(std::move(part));
    }
  }
  // A rigid wall may not overlap a plate (in either shape it takes) or
  // another wall: the contact and the SPH boundaries assume each point of
  // water sees one structure's face.
  const std::size_t n_plates = polygons.size();
  for (std::size_t k = 0; k < params.rigid_walls.size(); ++k) {
    const auto& wall = params.rigid_walls[k];
    for (std::size_t q = 0; q < polygons.size(); ++q) {
      if (!polygons_overlap(wall.vertices, polygons[q]) &&
          !(q < bent_from.size() && polygons_overlap(wall.vertices, bent_from[q])))
        continue;
      const std::string other = q < n_plates ? "plate " + std::to_string(q) + " (solid.plates[" + std::to_string(q) + "])"
                                             : "rigid wall '" + params.rigid_walls[q - n_plates].name + "'";
      coupling->child("rigid_walls").elements()[k].fail("rigid wall '" + wall.name + "' overlaps " + other);
    }
    polygons.push_back(wall.vertices);
  }
  const auto water = fluid::build_fluid(*fluid, common, polygons);
  if (params.bend_in && !(water->settle_time() > 0.0))
    coupling->fail("bend_in", "the structures bend in while the water settles: give fluid.settle_time > 0");
  auto model = std::make_shared<coupling::CoupledModel>(coupling::FluidPart{water, water}, std::move(parts), params,
                                                        common.body_force);
  model->set_plate_outlines(plate_outlines);
  return model;
}

}  // namespace seiche::app
