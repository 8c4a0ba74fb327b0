// The still water's hydrostatic load on a rigid wall as the wall moves.
#pragma once

#include <vector>

#include "seiche/core/scene.h"
#include "seiche/core/types.h"
#include "seiche/coupler/rigid_wall.h"

namespace seiche::app {

/// The rate, per unit of the motion's time function s, at which the still
/// water's pressure p = rho g (D - y) (zero above the level D) changes its
/// generalised load on a rigid wall: d/ds at s = 0 of
///   G(s) = sum over wet faces of int p(x) n(x) . V(x, s) ds,
/// with the wall placed at s by `motion` (RigidMotion::place_at_s), n the
/// face's normal out of the water, and V the virtual velocity (for the
/// force along x: (1, 0); for the moment about the pivot where it is at s:
/// ez x (x - P - A s)). A face lying on a tank wall at rest (a foot on the
/// floor) stays dry as it moves, as it is in a run. A pure translation along
/// x of upright faces gives 0; a wall of thickness t and height H rocking
/// about the middle of its foot under water (H <= D) gives the moment rate
/// -rho g Theta (t H^2 / 2 - t^3 / 12): the displaced water's buoyancy at
/// the centroid, less the dry foot's share (its pressure's gradient along
/// the tilted foot); through the surface (H > D), -rho g Theta t D^2 / 2.
/// The linear potential-flow load leaves this out; an SPH run's load holds
/// it. `outline`: counter-clockwise vertices at t = 0 (m); `level`: the
/// still surface over the wall (m).
struct HydrostaticRates {
  double force_x = 0.0;  ///< N/m per unit s
  double moment = 0.0;   ///< N m/m per unit s, about the pivot
};
HydrostaticRates hydrostatic_load_rate(const std::vector<Vec2>& outline, const coupling::RigidMotion& motion,
                                       const Tank& tank, double level, double density, double gravity);

}  // namespace seiche::app
