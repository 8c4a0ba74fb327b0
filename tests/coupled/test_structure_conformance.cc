// What every coupling::Structure must do for the coupler (issue 15, "a
// conformance suite"; the contract is in coupler/interfaces.h), checked on
// each implementation: the deal.II plate (solid_dealii), the rigid wall
// (coupler/), a structure the coupler holds while the water settles, and the
// spring fake of the coupler's tests.
//   - solve_step restarts from the accepted state, and leaves it alone;
//   - position() follows the trial state, accept_step() commits it;
//   - the call order is checked at run time: an accept_step() without a
//     solve_step() since the last one throws RunError;
//   - compliance() is the response of the last solve's time-discrete
//     tangent: against a finite difference of two solves;
//   - load_weights() sample the load at one point of the step (old + now = 1);
//   - a state saved and restored between steps (`seiche resume`) steps on to
//     the bit as the original does, for a structure that can be checkpointed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "coupler/fakes.h"
#include "scene_loader.h"
#include "seiche/core/errors.h"
#include "seiche/core/state.h"
#include "seiche/coupler/held_structure.h"
#include "seiche/coupler/rigid_wall.h"
#include "seiche/solid/solid.h"

using namespace seiche;
using coupling::NodalLoad;
using coupling::Structure;

namespace {

struct Subject {
  std::string name;
  std::function<std::shared_ptr<Structure>()> make;
  double dt;
  bool responds;  // moves under its loads (compliance not zero)
};
void PrintTo(const Subject& s, std::ostream* os) { *os << s.name; }  // ctest's test names

std::vector<Subject> subjects() {
  return {
      {"dealii_plate",
       [] {
         // The paper's plate, dry, prestressed by its weight (configs/dry_vibration.yaml).
         const app::Scene scene = app::load_scene(SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml", {});
         return std::shared_ptr<Structure>(solid::build_plates(scene.root.child("solid"), scene.common).at(0));
       },
       2.5e-4, true},
      {"rigid_wall",
       [] {
         coupling::RigidMotion m;
         m.type = coupling::RigidMotion::Type::sine;
         m.amplitude = Vec2(0.002, 0.0);
         m.rotation = 0.025;  // and rocking about its foot
         m.pivot = Vec2(0.15, 0.0);
         m.frequency = 2.0;
         return std::shared_ptr<Structure>(std::make_shared<coupling::RigidWall>(
             "wall", coupling::RigidWall::rectangle(Vec2(0.1485, 0.0), Vec2(0.003, 0.08)), m));
       },
       1e-3, false},
      {"spring_fake",
       [] {
         Eigen::MatrixXd K = Eigen::MatrixXd::Identity(8, 8) * 100.0;
         K(0, 2) = K(2, 0) = -10.0;
         return std::shared_ptr<Structure>(std::make_shared<coupling::testing::SpringStructure>(
             std::vector<Vec2>{{0, 0}, {0.01, 0}, {0.01, 0.01}, {0, 0.01}}, K));
       },
       1e-3, true},
      {"held_structure",
       [] {
         // The spring fake, displaced, bent in over 10 ms (the coupler's hold while the water settles).
         struct Owned {
           coupling::testing::SpringStructure spring{std::vector<Vec2>{{0, 0}, {0.01, 0}, {0.01, 0.01}, {0, 0.01}},
                                                     Eigen::MatrixXd::Identity(8, 8) * 100.0};
           std::unique_ptr<coupling::HeldStructure> held;
         };
         auto owned = std::make_shared<Owned>();
         for (int k = 0; k < 4; ++k) owned->spring.u_new.segment<2>(2 * k) = Vec2(0.001 * k, 0.0005);
         owned->spring.u_old = owned->spring.u_new;
         owned->held = std::make_unique<coupling::HeldStructure>(owned->spring, 0.01);
         return std::shared_ptr<Structure>(owned, owned->held.get());
       },
       1e-3, false},
  };
}

std::vector<Vec2> positions(const Structure& s) {
  std::vector<Vec2> x(s.n_boundary_nodes());
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = s.position(static_cast<int>(k));
  return x;
}
std::vector<Vec2> old_positions(const Structure& s) {
  std::vector<Vec2> x(s.n_boundary_nodes());
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = s.position_old(static_cast<int>(k));
  return x;
}
double largest_gap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, (a[k] - b[k]).norm());
  return d;
}

// A load on the boundary node farthest up (a plate's tip), N/m.
std::vector<NodalLoad> tip_load(const Structure& s, const Vec2& f) {
  int top = 0;
  for (std::size_t k = 0; k < s.n_boundary_nodes(); ++k)
    if (s.position(static_cast<int>(k)).y() > s.position(top).y()) top = static_cast<int>(k);
  return {{top, f}};
}

class Conformance : public ::testing::TestWithParam<Subject> {};

}  // namespace

TEST_P(Conformance, SolveStepRestartsFromTheAcceptedStateAndAcceptCommitsIt) {
  const Subject& c = GetParam();
  const auto s = c.make();
  const std::vector<Vec2> accepted = old_positions(*s);
  const auto load = tip_load(*s, Vec2(0.05, 0.0));
  s->solve_step(0.0, c.dt, load);
  const std::vector<Vec2> first = positions(*s);
  s->solve_step(0.0, c.dt, tip_load(*s, Vec2(-0.2, 0.1)));
  EXPECT_EQ(largest_gap(old_positions(*s), accepted), 0.0) << "solve_step moved the accepted state";
  s->solve_step(0.0, c.dt, load);
  EXPECT_LE(largest_gap(positions(*s), first), 1e-12) << "the same solve again is not the same trial state";
  s->accept_step();
  EXPECT_EQ(largest_gap(old_positions(*s), first), 0.0) << "accept_step did not commit the trial state";
}

TEST_P(Conformance, ComplianceIsTheResponseOfTheLastSolve) {
  const Subject& c = GetParam();
  const auto s = c.make();
  const Vec2 f(0.05, 0.0), df(0.02, 0.01);
  const auto load = tip_load(*s, f);
  s->solve_step(0.0, c.dt, load);
  const std::vector<Vec2> x0 = positions(*s);
  std::vector<Vec2> du;
  s->compliance({{load[0].node, df}}, du);
  ASSERT_EQ(du.size(), s->n_boundary_nodes());
  s->solve_step(0.0, c.dt, {{load[0].node, f + df}});
  const std::vector<Vec2> x1 = positions(*s);
  double size = 0.0, error = 0.0;
  for (std::size_t k = 0; k < du.size(); ++k) {
    size = std::max(size, (x1[k] - x0[k]).norm());
    error = std::max(error, (x1[k] - x0[k] - du[k]).norm());
  }
  std::printf("%s: response %.3e m, compliance off it by %.3e m\n", c.name.c_str(), size, error);
  if (c.responds) {
    EXPECT_GT(size, 0.0) << "the load did not move the structure";
    EXPECT_LE(error, 2e-3 * size) << "compliance " << error << " m off a response of " << size << " m";
  } else {
    EXPECT_EQ(size, 0.0);
    EXPECT_EQ(error, 0.0);
  }
}

TEST_P(Conformance, LoadWeightsSampleOnePointOfTheStep) {
  const Subject& c = GetParam();
  const auto s = c.make();
  const Structure::LoadWeights w = s->load_weights(c.dt);
  EXPECT_NEAR(w.old + w.now, 1.0, 1e-12);
  if (c.name == "dealii_plate") {
    EXPECT_NEAR(w.now, 1.42, 1e-12) << "Wilson-theta samples the load at t + theta dt (theta 1.42 in the scene)";
  }
}

// Call order, checked at run time: accepting a step that was never solved,
// accepting one twice, or accepting right after a restore is refused.
TEST_P(Conformance, AcceptWithoutASolveIsRefused) {
  const Subject& c = GetParam();
  const auto s = c.make();
  EXPECT_THROW(s->accept_step(), RunError) << c.name << " accepted a step it never solved";
  s->solve_step(0.0, c.dt, tip_load(*s, Vec2(0.05, 0.0)));
  s->accept_step();
  EXPECT_THROW(s->accept_step(), RunError) << c.name << " accepted the same step twice";
  StateArchive saved;
  try {
    s->save_state(saved, "s.");
  } catch (const RunError&) {
    return;  // cannot be checkpointed (the fake): nothing to restore
  }
  const auto fresh = c.make();
  fresh->solve_step(0.0, c.dt, tip_load(*fresh, Vec2(-0.05, 0.0)));  // a trial the restore must drop
  fresh->restore_state(saved, "s.");
  EXPECT_THROW(fresh->accept_step(), RunError) << c.name << " accepted a step after a restore without solving it";
}

TEST_P(Conformance, ARestoredStateStepsOnAsTheOriginal) {
  const Subject& c = GetParam();
  const auto s = c.make();
  const auto step = [&](int k) {
    s->solve_step(k * c.dt, c.dt, tip_load(*s, Vec2(0.05 * std::sin(0.3 * k), 0.0)));
    s->accept_step();
  };
  for (int k = 0; k < 3; ++k) step(k);
  StateArchive saved;
  try {
    s->save_state(saved, "s.");
  } catch (const RunError& e) {
    GTEST_SKIP() << c.name << " cannot be checkpointed: " << e.what();
  }
  const std::vector<Vec2> at_save = old_positions(*s);
  for (int k = 3; k < 8; ++k) step(k);
  const std::vector<Vec2> original = positions(*s);
  const auto fresh = c.make();
  fresh->restore_state(saved, "s.");
  EXPECT_EQ(largest_gap(old_positions(*fresh), at_save), 0.0) << "the restored state is not the saved one";
  for (int k = 3; k < 8; ++k) {
    fresh->solve_step(k * c.dt, c.dt, tip_load(*fresh, Vec2(0.05 * std::sin(0.3 * k), 0.0)));
    fresh->accept_step();
  }
  EXPECT_EQ(largest_gap(positions(*fresh), original), 0.0) << "the restored " << c.name << " stepped on elsewhere";
}

INSTANTIATE_TEST_SUITE_P(Structures, Conformance, ::testing::ValuesIn(subjects()),
                         [](const ::testing::TestParamInfo<Subject>& i) { return i.param.name; });
