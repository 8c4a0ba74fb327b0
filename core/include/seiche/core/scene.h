// What every part of a scene shares: the tank frame, time, gravity, excitation.
// The application reads these from the top-level keys and hands them to the
// builders of the `solid`, `fluid` and `coupling` sections.
#pragma once

#include <string>

#include "seiche/core/excitation.h"

namespace seiche {

/// The rigid tank: origin at its lower-left inner corner, x along its length,
/// y up. Everything is expressed in this (moving) frame.
struct Tank {
  double length = 0.30;  ///< m
  double height = 0.25;  ///< m
  bool contains(const Vec2& p, double tol = 0.0) const {
    return p.x() >= -tol && p.x() <= length + tol && p.y() >= -tol && p.y() <= height + tol;
  }
};

struct SceneCommon {
  std::string name;
  std::string scene_dir;   ///< folder of the scene file (for relative paths)
  double t_end = 1.0;      ///< s
  double dt = 0.0;         ///< s; 0 means "auto": the smallest dt the parts allow
  double dt_safety = 1.0;  ///< factor applied to the auto dt (time.dt_factor)
  Tank tank;
  BodyForce body_force;    ///< gravity and excitation
};

}  // namespace seiche
