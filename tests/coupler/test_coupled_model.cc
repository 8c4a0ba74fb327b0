// CoupledModel with fakes: a column resting on a rigid line, momentum balance,
// a prescribed-motion floor, no tunnelling at the largest velocity, an
// elastic (spring) structure, no energy gain, time series and barriers.
#include <gtest/gtest.h>

#include <cmath>

#include "fakes.h"
#include "test_sinks.h"
#include "seiche/coupler/coupled_model.h"
#include "seiche/coupler/geometry.h"

using namespace seiche;
using namespace seiche::coupling;
using seiche::coupling::testing::ScriptedParticles;
using seiche::coupling::testing::SpringStructure;

namespace {

// A slab whose top face is the line y = 0 (0.3 m long, 10 mm thick).
RigidWallParams floor_slab(RigidMotion motion = {}) {
  RigidWallParams w;
  w.name = "floor";
  w.vertices = RigidWall::rectangle(Vec2(0.0, -0.01), Vec2(0.3, 0.01));
  w.motion = motion;
  return w;
}

// n particles of mass m stacked from y = y0 with spacing a, joined by springs.
std::shared_ptr<ScriptedParticles> column(int n, double y0, double a, double m, double k,
                                          double c) {
  auto ps = std::make_shared<ScriptedParticles>();
  for (int i = 0; i < n; ++i) ps->add(Vec2(0.15, y0 + a * i), Vec2::Zero(), m);
  for (int i = 0; i + 1 < n; ++i) ps->springs.push_back({i, i + 1, k, a, c});
  return ps;
}

CoupledModel make_model(std::shared_ptr<ScriptedParticles> ps, std::vector<RigidWallParams> walls,
                        std::vector<StructurePart> structures = {}) {
  CouplingParams params;
  params.rigid_walls = std::move(walls);
  BodyForce body;
  body.gravity = ps->gravity;
  return CoupledModel({nullptr, ps}, std::move(structures), params, body);
}

}  // namespace

TEST(CoupledModel, ColumnRestsOnRigidLineWithReactionEqualToWeight) {
  const int n = 5;
  const double m = 1e-3, dt = 1e-4;
  auto ps = column(n, 0.0, 0.001, m, 500.0, 0.5);
  CoupledModel model = make_model(ps, {floor_slab()});
  double t = 0.0;
  for (int step = 0; step < 8000; ++step, t += dt) {
    model.step(t, dt);
    for (const Vec2& x : ps->x) ASSERT_GE(x.y(), -1e-15) << "penetration at step " << step;
  }
  const double weight = n * m * 9.81;
  seiche::testing::LastRowSink sink;
  model.record(sink);
  EXPECT_NEAR(sink.values["contact_force_y"], -weight, 1e-6 * weight);
  EXPECT_NEAR(sink.values["contact_force_x"], 0.0, 1e-12);
  EXPECT_EQ(sink.values["n_invaders"], 1.0);
  EXPECT_NEAR(ps->x[0].y(), 0.0, 1e-15);
  for (const Vec2& v : ps->v) EXPECT_LT(v.norm(), 1e-6);
}

TEST(CoupledModel, MomentumOfParticlesAndStructureBalances) {
  // Ballistic particles thrown at the floor at various angles and speeds.
  auto ps = std::make_shared<ScriptedParticles>();
  for (int i = 0; i < 20; ++i)
    ps->add(Vec2(0.05 + 0.01 * i, 0.0005 + 0.0001 * i), Vec2(0.3 * std::sin(i), -0.1 - 0.05 * i),
            1e-3 * (1.0 + 0.1 * i));
  CoupledModel model = make_model(ps, {floor_slab()});
  const double dt = 2e-4;
  double t = 0.0;
  int n_contact_steps = 0;
  for (int step = 0; step < 500; ++step, t += dt) {
    Vec2 p_before = Vec2::Zero();
    for (std::size_t i = 0; i < ps->x.size(); ++i) p_before += ps->m[i] * ps->v[i];
    model.step(t, dt);
    Vec2 p_after = Vec2::Zero();
    for (std::size_t i = 0; i < ps->x.size(); ++i) p_after += ps->m[i] * ps->v[i];
    // Change of the particles' momentum = gravity impulse + contact impulse,
    // and the contact impulse is minus what the structure receives.
    const Vec2 contact_impulse = p_after - p_before - dt * ps->total_mass() * ps->gravity;
    const Vec2 structure_impulse = dt * model.last_report().force[0];
    EXPECT_NEAR((contact_impulse + structure_impulse).norm(), 0.0, 1e-15) << "step " << step;
    if (model.last_report().n_active > 0) ++n_contact_steps;
    for (const Vec2& x : ps->x) ASSERT_GE(x.y(), -1e-15);
  }
  EXPECT_GT(n_contact_steps, 100);
}

TEST(CoupledModel, ParticlesRideAPrescribedMotionFloor) {
  // The floor moves as d = A (1 - cos(omega t)): 2 mm at 2 Hz, starting at
  // rest (peak acceleration 0.32 m/s^2 < g, so resting particles never lift off).
  RigidMotion motion;
  motion.type = RigidMotion::Type::sine;
  motion.amplitude = Vec2(0.0, 0.002);
  motion.frequency = 2.0;
  motion.phase = -0.5 * M_PI;
  auto ps = std::make_shared<ScriptedParticles>();
  for (int i = 0; i < 3; ++i) ps->add(Vec2(0.1 + 0.05 * i, 0.0), Vec2::Zero(), 1e-3);
  CoupledModel model = make_model(ps, {floor_slab(motion)});
  const double dt = 1e-4;
  double t = 0.0;
  double max_gap = 0.0, max_force_error = 0.0;
  for (int step = 0; step < 10000; ++step, t += dt) {
    model.step(t, dt);
    const double top = motion.displacement(t + dt).y();
    for (const Vec2& x : ps->x) {
      ASSERT_GE(x.y() - top, -1e-15) << "penetration at t = " << t;
      max_gap = std::max(max_gap, x.y() - top);
    }
    // Reaction = m (g + a_floor) per particle, the floor's acceleration
    // averaged over the step.
    const double a_floor = (motion.velocity(t + dt).y() - motion.velocity(t).y()) / dt;
    const double expected = -3e-3 * (9.81 + a_floor);
    if (step > 10)
      max_force_error = std::max(max_force_error,
                                 std::abs(model.last_report().force[0].y() - expected) / 3e-3 / 9.81);
  }
  EXPECT_LT(max_gap, 1e-7);  // they stay on it (within a few steps' free flight)
  EXPECT_LT(max_force_error, 0.02);
}

// The wall's kinematics: each point keeps its distance to the pivot, which
// translates with the wall; velocity and acceleration are the time
// derivatives of the position (central differences).
TEST(RigidMotion, RotationAboutAMovingPivot) {
  RigidMotion m;
  m.type = RigidMotion::Type::sine;
  m.amplitude = Vec2(0.003, -0.001);
  m.rotation = 0.2;
  m.pivot = Vec2(0.15, 0.0);
  m.frequency = 1.7;
  m.phase = 0.4;
  const Vec2 X(0.1515, 0.08);
  EXPECT_LT((m.place(X, 0.0) - X).norm(), 1e-15);
  const double h = 1e-5;
  for (const double t : {0.1, 0.37, 0.9}) {
    const Vec2 x = m.place(X, t);
    EXPECT_NEAR((x - m.pivot - m.displacement(t)).norm(), (X - m.pivot).norm(), 1e-15);
    const Vec2 v = (m.place(X, t + h) - m.place(X, t - h)) / (2 * h);
    const Vec2 a = (m.place(X, t + h) - 2.0 * x + m.place(X, t - h)) / (h * h);
    EXPECT_LT((m.velocity_at(x, t) - v).norm(), 1e-8 * v.norm()) << t;
    EXPECT_LT((m.acceleration_at(x, t) - a).norm(), 1e-4 * a.norm()) << t;
  }
}

// The moment series of a rigid wall: the water's wall loads about its pivot.
TEST(CoupledModel, RigidWallMomentAboutItsPivot) {
  RigidWallParams w;
  w.name = "flap";
  w.vertices = RigidWall::rectangle(Vec2(0.10, 0.0), Vec2(0.02, 0.04));  // edges 0..3: bottom, right, top, left
  w.motion.pivot = Vec2(0.11, 0.0);
  auto ps = std::make_shared<ScriptedParticles>();
  ps->add(Vec2(0.2, 0.1), Vec2::Zero(), 1e-3);  // far from the wall: no contact
  // 1 N/m along -x at each end of the right edge (0.12, 0) - (0.12, 0.04).
  std::vector<BarrierLoad> l(4);
  l[1] = {Vec2(-1.0, 0.0), Vec2(-1.0, 0.0)};
  ps->wall_load_script = {l, l};
  CoupledModel model = make_model(ps, {w});
  model.step(0.0, 1e-4);
  seiche::testing::LastRowSink sink;
  model.record(sink);
  EXPECT_NEAR(sink.values["pressure_force_x"], -2.0, 1e-12);
  // -(0 (-1)) - (0.04 (-1)): the top end's push turns it counter-clockwise.
  EXPECT_NEAR(sink.values["pressure_moment"], 0.04, 1e-12);
  EXPECT_EQ(sink.values["contact_moment"], 0.0);
}

TEST(CoupledModel, NoTunnellingAtTheLargestVelocity) {
  // 3 mm rigid plate; particles at 10 m/s, dt = 1 ms: 10 mm per step.
  RigidWallParams plate;
  plate.name = "plate";
  plate.vertices = RigidWall::rectangle(Vec2(0.1, 0.0), Vec2(0.003, 0.1));
  auto ps = std::make_shared<ScriptedParticles>();
  ps->gravity = Vec2::Zero();
  for (int i = 0; i < 10; ++i) {
    const double a = (-60.0 + 12.0 * i) * M_PI / 180.0;
    ps->add(Vec2(0.095, 0.05), 10.0 * Vec2(std::cos(a), std::sin(a)), 1e-3);
  }
  CoupledModel model = make_model(ps, {plate});
  EXPECT_NEAR(model.thickness()[0], 0.003, 1e-15);
  const double dt = 1e-3;
  for (int step = 0; step < 3; ++step) {
    model.step(step * dt, dt);
    for (const Vec2& x : ps->x) EXPECT_LE(x.x(), 0.1 + 1e-15) << "particle crossed the plate";
  }
  // The coupler limit: a quarter of the thickness per step at the largest speed.
  ps->v.assign(ps->v.size(), Vec2(10.0, 0.0));
  EXPECT_NEAR(model.coupler_dt_limit(), 0.25 * 0.003 / 10.0, 1e-15);
  EXPECT_NEAR(model.stable_dt(), 0.25 * 0.003 / 10.0, 1e-15);
}

TEST(CoupledModel, ElasticSpringStructureCarriesTheWeight) {
  // A 20 mm x 3 mm block on ground springs (known stiffness K), a column of 4
  // particles standing on its top face: at rest the contact loads equal the
  // weight and the block's displacement is K^-1 of those loads.
  std::vector<Vec2> nodes{{0.1, 0.0}, {0.12, 0.0}, {0.12, 0.003}, {0.1, 0.003}};
  Eigen::MatrixXd K = Eigen::MatrixXd::Identity(8, 8) * 2000.0;
  for (int k = 0; k < 4; ++k)
    for (int d = 0; d < 2; ++d) {
      const int l = (k + 1) % 4;
      K(2 * k + d, 2 * k + d) += 1000.0;
      K(2 * l + d, 2 * l + d) += 1000.0;
      K(2 * k + d, 2 * l + d) -= 1000.0;
      K(2 * l + d, 2 * k + d) -= 1000.0;
    }
  auto springs = std::make_shared<SpringStructure>(nodes, K);
  auto ps = column(4, 0.003, 0.001, 1e-3, 500.0, 0.5);
  ps->x[0].x() = ps->x[1].x() = ps->x[2].x() = ps->x[3].x() = 0.105;
  CoupledModel model = make_model(ps, {}, {{nullptr, springs}});
  const double dt = 1e-4;
  double t = 0.0;
  for (int step = 0; step < 10000; ++step, t += dt) {
    model.step(t, dt);
    // No particle inside the deformed block, up to the block's linearisation
    // in the edge's rotation over one step (second order: ~1e-11 m here).
    ASSERT_GE(signed_distance(ps->x[0], springs->position(2), springs->position(3)), -1e-10)
        << "step " << step;
  }
  const double weight = 4e-3 * 9.81;
  EXPECT_NEAR(model.last_report().force[0].y(), -weight, 1e-6 * weight);
  const Eigen::VectorXd u = K.ldlt().solve(springs->to_vector(springs->last_loads));
  EXPECT_NEAR((u - springs->u_new).norm(), 0.0, 1e-15);
  EXPECT_GT(-springs->u_new(7), 5e-6);  // the block really deflects (~10 um at node 3)
  EXPECT_LT(model.last_report().max_residual_overlap, 1e-12);
}

TEST(CoupledModel, UndampedColumnDroppedOnTheFloorGainsNoEnergy) {
  auto ps = column(4, 0.001, 0.001, 1e-3, 500.0, 0.0);
  CoupledModel model = make_model(ps, {floor_slab()});
  const double e0 = ps->energy();
  const double drop = ps->total_mass() * 9.81 * 0.001;  // energy of a 1 mm drop
  const double dt = 1e-4;
  double t = 0.0, max_gain = -1e300;
  const double pe0 = -ps->total_mass() * ps->gravity.dot(Vec2(0, 0));
  (void)pe0;
  std::vector<Vec2> x_start = ps->x;
  for (int step = 0; step < 20000; ++step, t += dt) {
    model.step(t, dt);
    max_gain = std::max(max_gain, ps->energy() - e0);
  }
  EXPECT_LT(max_gain, 1e-3 * drop);
  // The budget: gravity's work is minus the change of potential energy, and
  // the contact only dissipates.
  double dpe = 0.0;
  for (std::size_t i = 0; i < ps->x.size(); ++i) dpe += -ps->m[i] * ps->gravity.dot(ps->x[i] - x_start[i]);
  seiche::testing::LastRowSink sink;
  model.record(sink);
  EXPECT_NEAR(sink.values["work_gravity_fluid"], -dpe, 1e-12 * drop);
  EXPECT_GE(sink.values["contact_dissipation"], -1e-12 * drop);
  EXPECT_GT(sink.values["contact_dissipation"], 0.01 * drop);
  EXPECT_NEAR(sink.values["kinetic_energy_fluid"], model.kinetic_energy_fluid(), 0.0);
}

TEST(CoupledModel, RecordsTheSeriesAndSetsBarriers) {
  auto ps = column(2, 0.0, 0.001, 1e-3, 500.0, 0.5);
  RigidWallParams baffle;
  baffle.name = "baffle";
  baffle.vertices = RigidWall::rectangle(Vec2(0.2, 0.0), Vec2(0.003, 0.05));
  CoupledModel model = make_model(ps, {floor_slab(), baffle});
  EXPECT_EQ(ps->barriers.size(), 8u);  // 4 edges per rectangle
  model.step(0.0, 1e-4);
  seiche::testing::LastRowSink sink;
  model.record(sink);
  for (const char* name : {"n_invaders", "max_overlap", "contact_force_x", "contact_force_y",
                           "contact_force_x_baffle", "contact_force_y_baffle",
                           "kinetic_energy_fluid", "work_gravity_fluid", "work_table_fluid",
                           "contact_dissipation", "max_residual_overlap"})
    EXPECT_EQ(sink.values.count(name), 1u) << name;
  EXPECT_GT(sink.values["max_overlap"], 0.0);
  // Same names in the same order on every row.
  seiche::testing::LastRowSink again;
  model.step(1e-4, 1e-4);
  model.record(again);
  EXPECT_EQ(sink.names, again.names);
}

// The water's wall load reaches a structure where its time scheme balances
// loads: the final solve of a step gets old * P(t) + now * P(t + dt)
// (Structure::load_weights; Wilson-theta with theta = 1.42: -0.42, 1.42), the
// predictor solve P(t); with coupling.load_iterations = 1 the water's last
// force pass is redone once per step and its new load replaces P(t + dt).
TEST(CoupledModel, WallLoadIsSampledWithTheStructuresLoadWeights) {
  const double k = 1.0e6;
  const std::vector<Vec2> square = {{0.10, 0.02}, {0.12, 0.02}, {0.12, 0.04}, {0.10, 0.04}};
  auto springs = std::make_shared<SpringStructure>(square, k * Eigen::MatrixXd::Identity(8, 8));
  springs->weights = {-0.42, 1.42};
  // One load per barrier (4 edges), P0 before the first step, P1 after its
  // force pass, P2 after a redone pass; all on edge 0 (nodes 0 and 1).
  auto wall = [](double fx) {
    std::vector<BarrierLoad> l(4);
    l[0] = {Vec2(fx, 0.0), Vec2(0.0, 2.0 * fx)};
    return l;
  };
  for (int iterations : {0, 1}) {
    auto ps = std::make_shared<ScriptedParticles>();
    ps->add(Vec2(0.2, 0.1), Vec2::Zero(), 1e-3);  // far from the square: no contact
    ps->wall_load_script = {wall(1.0), wall(3.0), wall(7.0)};
    CouplingParams params;
    params.load_iterations = iterations;
    BodyForce body;
    body.gravity = ps->gravity;
    springs->n_solves = 0;
    CoupledModel model({nullptr, ps}, {{nullptr, springs}}, params, body);
    model.step(0.0, 1e-4);
    const Eigen::VectorXd f = springs->to_vector(springs->last_loads);
    const double p1 = iterations == 0 ? 3.0 : 7.0;
    const double expected = -0.42 * 1.0 + 1.42 * p1;
    EXPECT_NEAR(f(0), expected, 1e-12) << "iterations " << iterations;  // node 0, x
    EXPECT_NEAR(f(3), 2.0 * expected, 1e-12) << "iterations " << iterations;  // node 1, y
    EXPECT_NEAR(f.norm(), std::sqrt(5.0) * std::abs(expected), 1e-12);
    EXPECT_EQ(ps->redo_calls, iterations);
    EXPECT_EQ(springs->n_solves, 2 + iterations);  // predictor, final, one per load pass
    seiche::testing::LastRowSink sink;
    model.record(sink);
    EXPECT_NEAR(sink.values["pressure_force_x"], expected, 1e-12);
    EXPECT_EQ(sink.values.count("load_passes"), iterations == 0 ? 0u : 1u);
  }
}
