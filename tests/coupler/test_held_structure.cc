// HeldStructure: a structure held while the water settles, or bent in from
// its undeformed shape along the quintic ramp of held_structure.h.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "fakes.h"
#include "seiche/core/errors.h"
#include "seiche/coupler/held_structure.h"

using namespace seiche;
using namespace seiche::coupling;
using seiche::coupling::testing::SpringStructure;

namespace {

// A unit square of springs displaced by d at every node.
SpringStructure displaced_square(const Vec2& d) {
  SpringStructure s({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}, Eigen::MatrixXd::Identity(8, 8));
  for (int k = 0; k < 4; ++k) s.u_new.segment<2>(2 * k) = d;
  s.u_old = s.u_new;
  return s;
}

}  // namespace

TEST(HeldStructure, HeldWhereTheStructureStarts) {
  const SpringStructure s = displaced_square(Vec2(0.02, -0.01));
  HeldStructure held(s, 0.0);
  for (double t : {0.0, 0.3, 7.0}) {
    held.move_to(t);
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(held.position(k), s.position(k)) << t;
      EXPECT_EQ(held.velocity(k), Vec2::Zero());
    }
  }
  std::vector<Vec2> du;
  held.compliance({{0, Vec2(1.0, 0.0)}}, du);
  ASSERT_EQ(du.size(), 4u);
  for (const Vec2& v : du) EXPECT_EQ(v, Vec2::Zero());
}

TEST(HeldStructure, BentInFromRestToRest) {
  const Vec2 d(0.02, -0.01);
  const SpringStructure s = displaced_square(d);
  const double T = 0.4;
  HeldStructure held(s, T);
  // Undeformed at the start, at rest.
  EXPECT_EQ(held.position(2), Vec2(1, 1));
  held.move_to(0.0);
  EXPECT_EQ(held.position(2), Vec2(1, 1));
  EXPECT_EQ(held.velocity(2), Vec2::Zero());
  // Half-way: b = 1/2, db/dt = 15 / (8 T), d2b/dt2 = 0.
  held.move_to(0.5 * T);
  EXPECT_NEAR((held.position(2) - Vec2(1, 1) - 0.5 * d).norm(), 0.0, 1e-15);
  EXPECT_NEAR((held.velocity(2) - 15.0 / (8.0 * T) * d).norm(), 0.0, 1e-14);
  EXPECT_NEAR(held.prescribed_acceleration(2).norm(), 0.0, 1e-13);
  // The velocity is the position's rate and the acceleration the velocity's
  // (central differences), at s = 0.3 and 0.7.
  for (double t : {0.3 * T, 0.7 * T}) {
    const double e = 1e-6;
    held.move_to(t - e);
    const Vec2 x0 = held.position(1), v0 = held.velocity(1);
    held.move_to(t + e);
    const Vec2 x1 = held.position(1), v1 = held.velocity(1);
    held.move_to(t);
    EXPECT_NEAR(((x1 - x0) / (2 * e) - held.velocity(1)).norm(), 0.0, 1e-8) << t;
    EXPECT_NEAR(((v1 - v0) / (2 * e) - held.prescribed_acceleration(1)).norm(), 0.0, 1e-6) << t;
    EXPECT_GT(held.prescribed_acceleration(1).norm(), 0.01) << t;
  }
  // solve_step(t, dt) moves it to t + dt; the old position is the accepted one.
  held.solve_step(0.2 * T, 0.1 * T, {});
  const Vec2 accepted = held.position(1);
  held.accept_step();
  held.solve_step(0.3 * T, 0.5 * T, {});
  EXPECT_EQ(held.position_old(1), accepted);
  EXPECT_NE(held.position(1), accepted);
  held.accept_step();
  EXPECT_THROW(held.accept_step(), RunError);
  // At and after T: where the structure starts, at rest.
  for (double t_end : {T, 2.0 * T}) {
    held.move_to(t_end);
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(held.position(k), s.position(k));
      EXPECT_EQ(held.velocity(k), Vec2::Zero());
      EXPECT_EQ(held.prescribed_acceleration(k), Vec2::Zero());
    }
  }
  EXPECT_EQ(held.undeformed_position(3), Vec2(0, 1));
}
