// Assembles a coupled scene: plates (solid_dealii), rigid walls (coupler),
// the fluid (fluid_sph) generated around the structures, and the coupler's
// CoupledModel that drives them through the abstract interfaces.
#pragma once

#include <memory>

#include "seiche/core/config.h"
#include "seiche/core/model.h"
#include "seiche/core/scene.h"

namespace seiche::app {

/// `solid` may be null (fluid with rigid walls only); `coupling` may be null
/// (defaults). `plate_outlines`: output.plate_outlines.
std::shared_ptr<Model> build_coupled(const ConfigNode* solid, const ConfigNode* fluid, const ConfigNode* coupling,
                                     const SceneCommon& common, bool plate_outlines);

}  // namespace seiche::app
