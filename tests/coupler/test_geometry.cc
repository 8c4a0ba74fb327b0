// Point-edge geometry: projection features, Eq. 13, overlap, swept crossing,
// point-in-polygon.
#include <gtest/gtest.h>

#include <cmath>

#include "seiche/coupler/geometry.h"

using namespace seiche;
using namespace seiche::coupling;

namespace {
const Vec2 A(0.0, 0.0), B(0.01, 0.0);  // edge along +x: outward normal (0, -1)
}

TEST(PointEdge, InteriorProjection) {
  const auto r = point_edge_projection(Vec2(0.004, 0.002), A, B);
  EXPECT_EQ(r.feature, EdgeFeature::interior);
  EXPECT_NEAR(r.eta, 0.4, 1e-15);
  EXPECT_NEAR(r.distance, 0.002, 1e-15);
}

TEST(PointEdge, BothEndpoints) {
  const auto ra = point_edge_projection(Vec2(-0.003, 0.004), A, B);
  EXPECT_EQ(ra.feature, EdgeFeature::endpoint_a);
  EXPECT_EQ(ra.eta, 0.0);
  EXPECT_NEAR(ra.distance, 0.005, 1e-15);
  const auto rb = point_edge_projection(Vec2(0.013, -0.004), A, B);
  EXPECT_EQ(rb.feature, EdgeFeature::endpoint_b);
  EXPECT_EQ(rb.eta, 1.0);
  EXPECT_NEAR(rb.distance, 0.005, 1e-15);
}

TEST(PointEdge, NormalEtaAndOverlap) {
  EXPECT_NEAR((edge_normal(A, B) - Vec2(0.0, -1.0)).norm(), 0.0, 1e-15);
  // A point 1 mm on the inner side (+y here) at 30 % of the edge.
  const Vec2 p(0.003, 0.001);
  EXPECT_NEAR(signed_distance(p, A, B), -0.001, 1e-15);
  EXPECT_NEAR(contact_eta(p, A, B), 0.3, 1e-14);
  const Overlap o = overlap(p, A, B);
  EXPECT_NEAR(o.depth, 0.001, 1e-15);
  EXPECT_NEAR(o.eta, 0.3, 1e-14);
  // Eq. 13: eta = t . ((P - O) - P_F) / l, and P - O lies on the edge.
  const Vec2 foot = p - o.vector;
  EXPECT_NEAR(signed_distance(foot, A, B), 0.0, 1e-16);
  EXPECT_NEAR((foot - ((1 - o.eta) * A + o.eta * B)).norm(), 0.0, 1e-16);
  EXPECT_ANY_THROW(edge_normal(A, A));
}

TEST(SweptPointEdge, InteriorCrossingOfStaticEdge) {
  // From 2 mm outside (y < 0) to 1 mm inside, at x = 4 mm.
  const auto c = swept_point_edge(Vec2(0.004, -0.002), Vec2(0.004, 0.001), A, A, B, B, 1e-12);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->s, 2.0 / 3.0, 1e-14);
  EXPECT_NEAR(c->eta, 0.4, 1e-14);
  EXPECT_NEAR(c->approach_speed, 0.003, 1e-15);
  // The reverse path leaves the structure: no crossing.
  EXPECT_FALSE(swept_point_edge(Vec2(0.004, 0.001), Vec2(0.004, -0.002), A, A, B, B, 1e-12));
}

TEST(SweptPointEdge, CrossingAtBothEndpoints) {
  const auto ca = swept_point_edge(Vec2(0.0, -0.001), Vec2(0.0, 0.001), A, A, B, B, 1e-12);
  ASSERT_TRUE(ca);
  EXPECT_EQ(ca->eta, 0.0);
  const auto cb = swept_point_edge(Vec2(0.01, -0.001), Vec2(0.01, 0.001), A, A, B, B, 1e-12);
  ASSERT_TRUE(cb);
  EXPECT_EQ(cb->eta, 1.0);
  // Just beyond an endpoint: the line is crossed but not the segment.
  EXPECT_FALSE(swept_point_edge(Vec2(0.0101, -0.001), Vec2(0.0101, 0.001), A, A, B, B, 1e-12));
}

TEST(SweptPointEdge, MotionParallelToEdge) {
  // Sliding along the edge 1 mm outside, and exactly on it: no crossing.
  EXPECT_FALSE(swept_point_edge(Vec2(-0.002, -0.001), Vec2(0.012, -0.001), A, A, B, B, 1e-12));
  EXPECT_FALSE(swept_point_edge(Vec2(0.001, 0.0), Vec2(0.009, 0.0), A, A, B, B, 1e-12));
}

TEST(SweptPointEdge, GrazingTouchIsNoCrossing) {
  // Edge a = 0 fixed, b rotating from (1, 0) to (1, 1); the point moves from
  // (0.5, -0.25) to (1.5, 1.25). Then f(s) = -(s - 1/2)^2: the point touches
  // the edge (at its end b) at s = 1/2 and stays outside: a graze, not a crossing.
  const Vec2 a(0.0, 0.0);
  EXPECT_FALSE(swept_point_edge(Vec2(0.5, -0.25), Vec2(1.5, 1.25), a, a, Vec2(1.0, 0.0),
                                Vec2(1.0, 1.0), 1e-12));
  // Passing an endpoint from outside to outside.
  EXPECT_FALSE(swept_point_edge(Vec2(0.011, -0.001), Vec2(0.012, 0.001), A, A, B, B, 1e-12));
}

TEST(SweptPointEdge, MovingEdgeSweepsOverStaticPoint) {
  // A point 1 mm below the edge is outside; the edge moving down by 2 mm
  // passes it and the point ends 1 mm inside.
  const Vec2 p(0.005, -0.001);
  const Vec2 d(0.0, -0.002);
  const auto c = swept_point_edge(p, p, A, A + d, B, B + d, 1e-12);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->s, 0.5, 1e-14);
  EXPECT_NEAR(c->approach_speed, 0.002, 1e-15);
}

TEST(SweptPointEdge, RotatingEdgeUsesTheQuadratic) {
  // Edge a fixed at the origin, b moving from (0.01, 0) to (0, -0.01): the
  // edge turns clockwise over a static point 2 mm below it.
  const Vec2 p(0.005, -0.002);
  const Vec2 b0(0.01, 0.0), b1(0.0, -0.01);
  const auto c = swept_point_edge(p, p, A, A, b0, b1, 1e-12);
  ASSERT_TRUE(c);
  // At the crossing p is on the segment a-b(s).
  const Vec2 b = b0 + c->s * (b1 - b0);
  EXPECT_NEAR(signed_distance(p, A, b), 0.0, 1e-15);
  EXPECT_GT(c->eta, 0.0);
  EXPECT_LT(c->eta, 1.0);
}

TEST(SweptPointEdge, RestingParticleWithinToleranceIsFoundAgain) {
  // A particle left exactly on the edge (up to rounding) and pushed in by
  // gravity over the next step crosses at s = 0.
  const Vec2 p0(0.005, 1e-19), p1(0.005, 2e-9);
  const auto c = swept_point_edge(p0, p1, A, A, B, B, 1e-12);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->s, 0.0);
  // Deeper than the tolerance at the start: started inside, not a crossing.
  EXPECT_FALSE(swept_point_edge(Vec2(0.005, 1e-6), Vec2(0.005, 2e-6), A, A, B, B, 1e-12));
}
