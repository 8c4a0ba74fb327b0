// Point-edge geometry for node-to-line contact (paper section 2.3, Eq. 12-13).
//
// Small free functions in the style of the IPC Toolkit: each one that finds a
// nearest point also says which feature of the edge it is (endpoint a,
// endpoint b or the interior). All positions are in metres, in the tank frame.
// The general polygon and segment tests (area, point in polygon, segment
// intersection) are core/geometry.h's.
//
// Sign conventions (shared with interfaces.h): an edge (a, b) of a closed
// counter-clockwise boundary has the outward normal n = (dy, -dx) / |b - a|.
// The signed distance of a point p from the edge's line is n . (p - a):
// positive outside the structure, negative inside. The penetration depth
// (the paper's overlap, as a positive number) is g = -n . (p - a).
#pragma once

#include <optional>
#include <vector>

#include "seiche/core/geometry.h"  // segments, polygons: one rule each, shared with the fluid
#include "seiche/core/types.h"

namespace seiche::coupling {

/// Which feature of an edge a point is closest to.
enum class EdgeFeature { endpoint_a, endpoint_b, interior };

/// Nearest point of segment [a, b] to p.
struct PointEdgeProjection {
  double eta = 0.0;          ///< parameter of the nearest point, in [0, 1] (0 at a, 1 at b)
  Vec2 closest{0.0, 0.0};    ///< (1 - eta) a + eta b (m)
  double distance = 0.0;     ///< |p - closest| (m)
  EdgeFeature feature = EdgeFeature::interior;
};

/// Nearest point of segment [a, b] to p, with the feature it lies on. A
/// degenerate edge (a == b) reports endpoint_a.
PointEdgeProjection point_edge_projection(const Vec2& p, const Vec2& a, const Vec2& b);

/// Outward normal of a counter-clockwise edge: (b - a) rotated by -90 degrees,
/// unit length. Throws RunError for a degenerate edge.
Vec2 edge_normal(const Vec2& a, const Vec2& b);

/// Signed distance n . (p - a) of p from the line of edge (a, b) (m):
/// positive on the outward side.
double signed_distance(const Vec2& p, const Vec2& a, const Vec2& b);

/// Paper Eq. 13: eta = t . ((P - O) - P_F) / l with t the unit tangent, i.e. the
/// position of the foot point of P on the line through F = a, S = b, as a
/// fraction of the edge length l. Not clamped (may fall outside [0, 1]).
double contact_eta(const Vec2& p, const Vec2& a, const Vec2& b);

/// Overlap of an invader (paper Eq. 12-13).
struct Overlap {
  Vec2 normal{0.0, 0.0};   ///< outward unit normal of the edge
  double depth = 0.0;      ///< g = -n . (p - a) (m); > 0 when p is on the inner side
  double eta = 0.0;        ///< Eq. 13, clamped to [0, 1]
  Vec2 vector{0.0, 0.0};   ///< O = -g n: from the contact point on the line to p (m)
};

/// Overlap of point p against edge (a, b) along the edge normal.
Overlap overlap(const Vec2& p, const Vec2& a, const Vec2& b);

/// Result of the swept test of a moving point against a moving edge.
struct SweptCrossing {
  double s = 0.0;     ///< fraction of the step at which the point reaches the edge, in [0, 1]
  double eta = 0.0;   ///< where on the edge it crosses, in [0, 1]
  double approach_speed = 0.0;  ///< -n . (v_point - v_edge) at the crossing (m per step), >= 0
};

/// Continuous (swept) test: the point moves linearly p0 -> p1 and the edge's
/// endpoints move linearly a0 -> a1, b0 -> b1 over the step. Returns the
/// earliest s in [0, 1] at which the point lies on the segment while moving
/// from the outward side to the inner side (a point that only leaves, or moves
/// parallel to the edge, does not cross). A point that starts within `tol`
/// (m) on the inner side counts as starting on the edge, so a particle resting
/// on the boundary after a correction is found again. The condition
/// (b(s) - a(s)) x (p(s) - a(s)) = 0 is a quadratic in s, solved exactly.
std::optional<SweptCrossing> swept_point_edge(const Vec2& p0, const Vec2& p1, const Vec2& a0,
                                              const Vec2& a1, const Vec2& b0, const Vec2& b1,
                                              double tol);

}  // namespace seiche::coupling
