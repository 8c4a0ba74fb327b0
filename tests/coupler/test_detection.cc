// Detection: grid broad phase against brute force on random data, corners,
// tunnelling through a thin plate, far particles cost nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fakes.h"
#include "seiche/coupler/detection.h"
#include "seiche/coupler/rigid_wall.h"

using namespace seiche;
using namespace seiche::coupling;
using seiche::coupling::testing::ScriptedParticles;
using seiche::coupling::testing::ScriptedStructure;

namespace {

ScriptedParticles one_particle(const Vec2& from, const Vec2& to) {
  ScriptedParticles ps;
  ps.add(to, Vec2::Zero(), 1e-3);
  ps.x_old[0] = from;
  return ps;
}

// A vertical 3 mm x 100 mm plate standing at x = 0.1, bent over the step:
// its tip moves from `tip_old` to `tip_new` along x, parabolically in height.
ScriptedStructure bending_plate(double tip_old, double tip_new) {
  ScriptedStructure plate(rectangle_outline(Vec2(0.1, 0.0), Vec2(0.003, 0.1), 2, 40));
  for (std::size_t k = 0; k < plate.x_new.size(); ++k) {
    const double y = plate.x_old[k].y();
    plate.x_old[k].x() += tip_old * (y / 0.1) * (y / 0.1);
    plate.x_new[k].x() += tip_new * (y / 0.1) * (y / 0.1);
  }
  return plate;
}

}  // namespace

TEST(Detection, GridEqualsBruteForceOnRandomData) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // The plate bending over the step (tip moves by 2 mm), and a rigid wedge
  // moving through the scene.
  ScriptedStructure plate = bending_plate(0.001, 0.003);
  ScriptedStructure wedge({{0.15, 0.02}, {0.2, 0.02}, {0.17, 0.06}});
  wedge.label = "wedge";
  for (auto& x : wedge.x_new) x += Vec2(0.001, -0.0015);
  ScriptedParticles ps;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Vec2 x0(0.08 + 0.14 * u(rng), -0.005 + 0.12 * u(rng));
    const double r = 0.0015 * u(rng), phi = 2 * M_PI * u(rng);
    ps.add(x0 + r * Vec2(std::cos(phi), std::sin(phi)), Vec2::Zero(), 1e-3);
    ps.x_old.back() = x0;
  }
  const std::vector<const Structure*> structures{&plate, &wedge};
  ContactDetector detector;
  std::vector<Contact> fast;
  detector.detect(structures, ps, fast);
  const auto slow = detect_brute_force(structures, ps);
  ASSERT_EQ(fast.size(), slow.size());
  int n_inside_only = 0, n_on_wedge = 0;
  for (std::size_t k = 0; k < fast.size(); ++k) {
    EXPECT_TRUE(fast[k] == slow[k]) << "contact " << k << " particle " << fast[k].particle;
    EXPECT_EQ(fast[k].eta, slow[k].eta);
    EXPECT_EQ(fast[k].depth, slow[k].depth);
    if (fast[k].s > 1.0) ++n_inside_only;
    if (fast[k].structure == 1) ++n_on_wedge;
  }
  // The data exercise both structures and both kinds of invader.
  EXPECT_GT(fast.size(), 100u);
  EXPECT_GT(n_on_wedge, 10);
  EXPECT_GT(n_inside_only, 10);
  // Particles away from both structures were not tested against any edge.
  EXPECT_LT(detector.stats().n_in_boxes, static_cast<std::size_t>(n) / 2);
  // On the particle system's threads: the same contacts in the same order,
  // the same counts.
  const DetectionStats serial = detector.stats();
  ps.threads = 3;
  std::vector<Contact> parallel;
  detector.detect(structures, ps, parallel);
  ASSERT_EQ(parallel.size(), fast.size());
  for (std::size_t k = 0; k < fast.size(); ++k) EXPECT_TRUE(parallel[k] == fast[k]) << "contact " << k;
  EXPECT_EQ(detector.stats().n_in_boxes, serial.n_in_boxes);
  EXPECT_EQ(detector.stats().n_pair_tests, serial.n_pair_tests);
}

TEST(Detection, InsideTestOnTheGridEqualsTheWindingNumber) {
  // Particles that do not move (no crossing: only the inside test can find
  // them), on the bent plate's nodes' own heights, where the winding rule's
  // half-open ends decide, and on a lattice across the plate and a
  // non-convex notch; the grid's row test against every edge's.
  ScriptedStructure plate = bending_plate(0.004, 0.006);
  ScriptedStructure notch({{0.15, 0.0}, {0.19, 0.0}, {0.19, 0.04}, {0.17, 0.01}, {0.15, 0.04}});
  ScriptedParticles ps;
  for (const Vec2& node : plate.x_new)
    for (double dx : {-0.0031, -0.0015, -1e-4, 0.0, 1e-4, 0.0015, 0.0031}) ps.add(node + Vec2(dx, 0.0), Vec2::Zero(), 1e-3);
  for (int i = 0; i <= 60; ++i)
    for (int j = 0; j <= 60; ++j) ps.add(Vec2(0.095 + 0.1 * i / 60.0, -0.001 + 0.105 * j / 60.0), Vec2::Zero(), 1e-3);
  ps.x_old = ps.x;
  const std::vector<const Structure*> structures{&plate, &notch};
  ContactDetector detector;
  std::vector<Contact> fast;
  detector.detect(structures, ps, fast);
  const auto slow = detect_brute_force(structures, ps);
  ASSERT_EQ(fast.size(), slow.size());
  for (std::size_t k = 0; k < fast.size(); ++k) EXPECT_TRUE(fast[k] == slow[k]) << "contact " << k;
  int on_plate = 0, in_notch = 0;
  for (const Contact& c : fast) (c.structure == 0 ? on_plate : in_notch)++;
  EXPECT_GT(on_plate, 100);
  EXPECT_GT(in_notch, 100);
}

TEST(Detection, FarParticlesCostNothing) {
  RigidWall wall("plate", RigidWall::rectangle(Vec2(0.1, 0.0), Vec2(0.003, 0.1)));
  wall.solve_step(0.0, 1e-4, {});
  ScriptedParticles ps;
  for (int i = 0; i < 1000; ++i) ps.add(Vec2(0.2 + 1e-4 * i, 0.05), Vec2::Zero(), 1e-3);
  ContactDetector detector;
  std::vector<Contact> contacts;
  detector.detect({&wall}, ps, contacts);
  EXPECT_TRUE(contacts.empty());
  EXPECT_EQ(detector.stats().n_in_boxes, 0u);
  EXPECT_EQ(detector.stats().n_pair_tests, 0u);
}

TEST(Detection, CornerEntryGetsOneContactOnTheCrossedEdge) {
  // 10 mm square; edges 0 bottom, 1 right, 2 top, 3 left.
  ScriptedStructure square({{0.0, 0.0}, {0.01, 0.0}, {0.01, 0.01}, {0.0, 0.01}});
  ContactDetector detector;
  std::vector<Contact> contacts;
  // Enters through the right edge near the top-right corner and ends nearer
  // the top edge: the contact is on the right edge, the one it crossed.
  auto ps = one_particle(Vec2(0.0110, 0.01005), Vec2(0.0098, 0.00995));
  detector.detect({&square}, ps, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].edge, 1);
  EXPECT_NEAR(contacts[0].normal.x(), 1.0, 1e-15);
  EXPECT_NEAR(contacts[0].depth, 0.0002, 1e-15);
  // The mirror path enters through the top edge.
  ps = one_particle(Vec2(0.01005, 0.0110), Vec2(0.00995, 0.0098));
  detector.detect({&square}, ps, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].edge, 2);
  // Exactly through the vertex, diagonally: both edges are hit at the same
  // time with the same approach speed; one contact, on the lower edge index.
  ps = one_particle(Vec2(0.0105, 0.0105), Vec2(0.0095, 0.0095));
  detector.detect({&square}, ps, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].edge, 1);
  // Through the vertex but steeper: the top edge is approached faster.
  ps = one_particle(Vec2(0.0101, 0.0110), Vec2(0.0099, 0.0090));
  detector.detect({&square}, ps, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].edge, 2);
  EXPECT_EQ(detect_brute_force({&square}, ps), contacts);
}

TEST(Detection, NoTunnellingThroughAThinPlate) {
  // 3 mm plate; a particle moving 8 mm in one step ends beyond it, yet the
  // swept test finds the entry face and the depth to close is 6 mm.
  RigidWall plate("plate", RigidWall::rectangle(Vec2(0.1, 0.0), Vec2(0.003, 0.1)));
  plate.solve_step(0.0, 1e-3, {});
  ContactDetector detector;
  std::vector<Contact> contacts;
  for (double angle_deg : {0.0, 20.0, -45.0, 70.0}) {
    const double a = angle_deg * M_PI / 180.0;
    const Vec2 from = Vec2(0.098, 0.05);
    const Vec2 to = from + 0.008 / std::cos(a) * Vec2(std::cos(a), std::sin(a));
    auto ps = one_particle(from, to);
    detector.detect({&plate}, ps, contacts);
    ASSERT_EQ(contacts.size(), 1u) << angle_deg;
    EXPECT_NEAR(contacts[0].normal.x(), -1.0, 1e-15) << angle_deg;
    EXPECT_NEAR(contacts[0].depth, to.x() - 0.1, 1e-14) << angle_deg;
  }
}

TEST(Detection, MovingPlateSweepsOverParticles) {
  // The plate moves 5 mm to the right in one step over particles at rest.
  RigidMotion motion;
  motion.type = RigidMotion::Type::sine;
  motion.amplitude = Vec2(0.005, 0.0);
  motion.frequency = 0.25;  // quarter period = 1 s: d(1) = A
  RigidWall plate("plate", RigidWall::rectangle(Vec2(0.1, 0.0), Vec2(0.003, 0.1)), motion);
  plate.solve_step(0.0, 1.0, {});
  ScriptedParticles ps;
  ps.add(Vec2(0.105, 0.05), Vec2::Zero(), 1e-3);   // swept over: ends on the left face, 3 mm behind the right one
  ps.add(Vec2(0.1065, 0.05), Vec2::Zero(), 1e-3);  // ends inside
  ps.add(Vec2(0.112, 0.05), Vec2::Zero(), 1e-3);   // not reached
  ContactDetector detector;
  std::vector<Contact> contacts;
  detector.detect({&plate}, ps, contacts);
  ASSERT_EQ(contacts.size(), 2u);
  for (const Contact& c : contacts) EXPECT_NEAR(c.normal.x(), 1.0, 1e-15);  // the right face
  EXPECT_NEAR(contacts[0].depth, 0.108 - 0.105, 1e-14);
  EXPECT_NEAR(contacts[1].depth, 0.108 - 0.1065, 1e-14);
}
