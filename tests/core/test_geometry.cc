// The one set of plane-geometry rules (core/geometry.h) that the fluid's pair
// barriers and seeding, the coupler's detection and the scene checks share.
#include <gtest/gtest.h>

#include <vector>

#include "seiche/core/geometry.h"

namespace {

using seiche::Vec2;

TEST(Geometry, AreaAndWindingPointInBoundary) {
  const std::vector<Vec2> sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_NEAR(seiche::polygon_signed_area(sq), 1.0, 1e-15);
  const std::vector<Vec2> cw(sq.rbegin(), sq.rend());
  EXPECT_NEAR(seiche::polygon_signed_area(cw), -1.0, 1e-15);
  const std::vector<std::pair<int, int>> edges{{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  EXPECT_TRUE(seiche::point_in_boundary(Vec2(0.5, 0.5), sq, edges));
  EXPECT_FALSE(seiche::point_in_boundary(Vec2(1.5, 0.5), sq, edges));
  EXPECT_FALSE(seiche::point_in_boundary(Vec2(0.5, -0.1), sq, edges));
  // Non-convex L shape, and the same polygon clockwise.
  const std::vector<Vec2> L{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const std::vector<Vec2> Lcw(L.rbegin(), L.rend());
  for (const auto* poly : {&L, &Lcw}) {
    EXPECT_TRUE(seiche::point_in_polygon(Vec2(0.5, 1.5), *poly));
    EXPECT_TRUE(seiche::point_in_polygon(Vec2(1.5, 0.5), *poly));
    EXPECT_FALSE(seiche::point_in_polygon(Vec2(1.5, 1.5), *poly));
    EXPECT_FALSE(seiche::point_in_polygon(Vec2(-0.5, 0.5), *poly));
  }
}

TEST(Geometry, ClosedSegmentsIntersectWhenTheyCrossTouchOrOverlap) {
  using seiche::segments_intersect;
  EXPECT_TRUE(segments_intersect(Vec2(0, 0), Vec2(1, 1), Vec2(0, 1), Vec2(1, 0)));   // crossing
  EXPECT_FALSE(segments_intersect(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(1, 1)));  // parallel, apart
  EXPECT_TRUE(segments_intersect(Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(2, 1)));   // touching at an end
  EXPECT_TRUE(segments_intersect(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 0), Vec2(0.5, 1)));  // an end on the other
  EXPECT_TRUE(segments_intersect(Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(3, 0)));   // collinear, overlapping
  EXPECT_FALSE(segments_intersect(Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(3, 0)));  // collinear, apart
  // Collinear only to rounding (two segments of one slanted face; one
  // orientation product a last bit off zero, the other zero): apart.
  EXPECT_FALSE(segments_intersect(Vec2(0.14925, 0.0075), Vec2(0.149, 0.005), Vec2(0.14875, 0.0025),
                                  Vec2(0.1485, 0.0)));
  EXPECT_FALSE(segments_intersect(Vec2(0, 0), Vec2(1, 0), Vec2(2, -1), Vec2(2, 1)));  // on the line, beyond the end
  // A segment that is a point: on the other segment or not, either way round.
  EXPECT_FALSE(segments_intersect(Vec2(0, 0), Vec2(1, 0), Vec2(5, 0), Vec2(5, 0)));
  EXPECT_TRUE(segments_intersect(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 0), Vec2(0.5, 0)));
  EXPECT_FALSE(segments_intersect(Vec2(5, 0), Vec2(5, 0), Vec2(0, 0), Vec2(1, 0)));
  EXPECT_FALSE(segments_intersect(Vec2(0, 0), Vec2(0, 0), Vec2(3, 7), Vec2(3, 7)));
  EXPECT_TRUE(segments_intersect(Vec2(3, 7), Vec2(3, 7), Vec2(3, 7), Vec2(3, 7)));
  // The scalar form is the same test.
  EXPECT_TRUE(segments_intersect(0.0, 0.0, 1.0, 1.0, Vec2(0, 1), Vec2(1, 0)));
}

TEST(Geometry, SegmentCrossingGivesTheParameterAlongTheFirstSegment) {
  const Vec2 a(-1, 0), b(1, 0);
  EXPECT_DOUBLE_EQ(seiche::segment_crossing(0.0, -1.0, 0.0, 1.0, a, b), 0.5);
  EXPECT_DOUBLE_EQ(seiche::segment_crossing(0.0, -1.0, 0.0, 3.0, a, b), 0.25);
  EXPECT_EQ(seiche::segment_crossing(0.0, -1.0, 0.0, 1.0, a, b, 0.6), -1.0);  // met before t_min
  EXPECT_EQ(seiche::segment_crossing(0.0, 1.0, 0.0, 2.0, a, b), -1.0);        // does not reach it
  EXPECT_EQ(seiche::segment_crossing(-1.0, 1.0, 1.0, 1.0, a, b), -1.0);       // parallel
  EXPECT_EQ(seiche::segment_crossing(2.0, -1.0, 2.0, 1.0, a, b), -1.0);       // beyond its end
  EXPECT_EQ(seiche::segment_crossing(-2.0, 0.0, 2.0, 0.0, a, b), -1.0);       // collinear
  // t_min < 0: a start just past the segment still sees it, at t = 0.
  EXPECT_EQ(seiche::segment_crossing(0.0, 1e-9, 0.0, 1.0, a, b, -0.01), 0.0);
  EXPECT_EQ(seiche::segment_crossing(0.0, 1e-9, 0.0, 1.0, a, b), -1.0);
}

TEST(Geometry, DistanceToSegmentAndPolygonOverlap) {
  EXPECT_DOUBLE_EQ(seiche::distance_to_segment(Vec2(0.5, 2.0), Vec2(0, 0), Vec2(1, 0)), 2.0);
  EXPECT_DOUBLE_EQ(seiche::distance_to_segment(Vec2(4.0, 4.0), Vec2(0, 0), Vec2(1, 0)), 5.0);  // nearest the end
  EXPECT_DOUBLE_EQ(seiche::distance_to_segment(Vec2(3.0, 4.0), Vec2(0, 0), Vec2(0, 0)), 5.0);  // a point
  const std::vector<Vec2> a{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Vec2> inside{{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}};
  const std::vector<Vec2> apart{{2, 0}, {3, 0}, {3, 1}, {2, 1}};
  const std::vector<Vec2> touching{{1, 0}, {2, 0}, {2, 1}, {1, 1}};
  EXPECT_TRUE(seiche::polygons_overlap(a, inside));
  EXPECT_TRUE(seiche::polygons_overlap(inside, a));
  EXPECT_FALSE(seiche::polygons_overlap(a, apart));
  EXPECT_TRUE(seiche::polygons_overlap(a, touching));
}

}  // namespace
