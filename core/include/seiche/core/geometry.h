// Plane geometry shared by every part: segment intersection, point in
// polygon, polygon area, distance to a segment. One rule for each, tested
// once (tests/core/test_geometry.cc); the contact's point-edge geometry
// builds on these in coupler/geometry.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "seiche/core/types.h"

namespace seiche {

/// z component of u x v.
inline double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

/// Closed segments [p, q] and [a, b] intersect: crossing, touching at an end
/// or overlapping along a common line all count. Scalar form for the SPH
/// pair loops (products only when the segments are apart).
inline bool segments_intersect(double px, double py, double qx, double qy, const Vec2& a, const Vec2& b) {
  const double ex = b.x() - a.x(), ey = b.y() - a.y();
  const double d1 = ex * (py - a.y()) - ey * (px - a.x());
  const double d2 = ex * (qy - a.y()) - ey * (qx - a.x());
  if ((d1 > 0.0 && d2 > 0.0) || (d1 < 0.0 && d2 < 0.0)) return false;
  const double fx = qx - px, fy = qy - py;
  const double d3 = fx * (a.y() - py) - fy * (a.x() - px);
  const double d4 = fx * (b.y() - py) - fy * (b.x() - px);
  if ((d3 > 0.0 && d4 > 0.0) || (d3 < 0.0 && d4 < 0.0)) return false;
  // Collinear, or so nearly that the signs above are rounding (|d| within
  // 1e-12 of |ab| times p's and q's distances from a: two edges of one
  // straight face given as several segments): overlap of the projections.
  const double near = 1e-12 * (std::abs(ex) + std::abs(ey)) *
                      (std::abs(px - a.x()) + std::abs(py - a.y()) + std::abs(qx - a.x()) + std::abs(qy - a.y()));
  if (std::abs(d1) <= near && std::abs(d2) <= near) {
    const double len2 = ex * ex + ey * ey;
    if (len2 == 0.0) {  // [a, b] is a point, on the line of p -> q: is it on [p, q]?
      const double f2 = fx * fx + fy * fy;
      const double s = (a.x() - px) * fx + (a.y() - py) * fy;
      return f2 == 0.0 ? (a.x() == px && a.y() == py) : (s >= 0.0 && s <= f2);
    }
    const double t0 = (px - a.x()) * ex + (py - a.y()) * ey;
    const double t1 = (qx - a.x()) * ex + (qy - a.y()) * ey;
    return std::max(t0, t1) >= 0.0 && std::min(t0, t1) <= len2;
  }
  return true;
}

inline bool segments_intersect(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  return segments_intersect(p.x(), p.y(), q.x(), q.y(), a, b);
}

/// Where the part of p -> q from p + t_min (q - p) to q meets the closed
/// segment [a, b]: the parameter t along p -> q (0 at p, never below 0);
/// -1 if they do not meet or are parallel. The ghost boundary's
/// line-of-sight test (t_min < 0 lets a point just on the wall see through it).
inline double segment_crossing(double px, double py, double qx, double qy, const Vec2& a, const Vec2& b,
                               double t_min = 0.0) {
  // Orientation tests first (products only: most pairs cross nothing).
  const double ex = b.x() - a.x(), ey = b.y() - a.y();
  const double d1 = ex * (py - a.y()) - ey * (px - a.x());  // side of p (times |ab|)
  const double d2 = ex * (qy - a.y()) - ey * (qx - a.x());  // side of q
  const double d0 = t_min == 0.0 ? d1 : d1 + t_min * (d2 - d1);  // side of p + t_min (q - p)
  if ((d0 > 0.0 && d2 > 0.0) || (d0 < 0.0 && d2 < 0.0)) return -1.0;
  const double fx = qx - px, fy = qy - py;
  const double d3 = fx * (a.y() - py) - fy * (a.x() - px);
  const double d4 = fx * (b.y() - py) - fy * (b.x() - px);
  if ((d3 > 0.0 && d4 > 0.0) || (d3 < 0.0 && d4 < 0.0)) return -1.0;
  const double den = d1 - d2;
  if (den == 0.0) return -1.0;  // parallel or collinear
  return std::max(d1 / den, 0.0);
}

/// Distance from p to the closed segment [a, b] (m).
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

/// Signed area of a closed polygon (m^2), > 0 for counter-clockwise vertices.
double polygon_signed_area(const std::vector<Vec2>& vertices);

/// Edge a -> b's part of the winding number about p: +1 if it crosses the
/// ray from p towards +x upwards, -1 downwards, else 0 (Sunday's rule: an
/// edge counts where a.y <= p.y < b.y or b.y <= p.y < a.y, and only one
/// crossing at x > p.x). An edge that does not meet that ray gives 0.
inline int winding_crossing(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double side = cross(b - a, p - a);
  if (a.y() <= p.y()) return b.y() > p.y() && side > 0.0 ? 1 : 0;
  return b.y() <= p.y() && side < 0.0 ? -1 : 0;
}

/// Point in a closed boundary given as edges between points (indices into
/// `points`), by the winding number (the sum of winding_crossing), so several
/// loops and non-convex outlines work. Points on the boundary may come out
/// either way.
bool point_in_boundary(const Vec2& p, const std::vector<Vec2>& points,
                       const std::vector<std::pair<int, int>>& edges);

/// The same for one closed polygon (vertex list, either orientation).
bool point_in_polygon(const Vec2& p, const std::vector<Vec2>& polygon);

/// True if two closed polygons share interior: an edge of one meets an edge
/// of the other, or one lies inside the other. Outlines that only touch
/// along an edge or at a corner count as overlapping too.
bool polygons_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

}  // namespace seiche
