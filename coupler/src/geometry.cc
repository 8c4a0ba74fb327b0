// Point-edge geometry; see geometry.h for the sign conventions.
#include "seiche/coupler/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "seiche/core/errors.h"

namespace seiche::coupling {

namespace {

// Real roots of A s^2 + B s + C = 0, ascending. The quadratic term is dropped
// when it is negligible against the others (an edge that does not rotate or
// stretch over the step makes the condition linear).
int solve_quadratic(double A, double B, double C, std::array<double, 2>& roots) {
  const double scale = std::abs(B) + std::abs(C);
  if (std::abs(A) <= 1e-14 * scale || A == 0.0) {
    if (B == 0.0) return 0;
    roots[0] = -C / B;
    return 1;
  }
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return 0;
  // Stable form: avoid cancellation between -B and sqrt(disc).
  const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
  double r0 = q / A;
  double r1 = (q != 0.0) ? C / q : r0;
  if (r0 > r1) std::swap(r0, r1);
  roots[0] = r0;
  roots[1] = r1;
  return 2;
}

}  // namespace

PointEdgeProjection point_edge_projection(const Vec2& p, const Vec2& a, const Vec2& b) {
  PointEdgeProjection r;
  const Vec2 e = b - a;
  const double l2 = e.squaredNorm();
  if (l2 == 0.0) {
    r.eta = 0.0;
    r.feature = EdgeFeature::endpoint_a;
  } else {
    const double t = e.dot(p - a) / l2;
    if (t <= 0.0) {
      r.eta = 0.0;
      r.feature = EdgeFeature::endpoint_a;
    } else if (t >= 1.0) {
      r.eta = 1.0;
      r.feature = EdgeFeature::endpoint_b;
    } else {
      r.eta = t;
      r.feature = EdgeFeature::interior;
    }
  }
  r.closest = (1.0 - r.eta) * a + r.eta * b;
  r.distance = (p - r.closest).norm();
  return r;
}

Vec2 edge_normal(const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double l = e.norm();
  SEICHE_CHECK(l > 0.0, "degenerate boundary edge at (" + std::to_string(a.x()) + ", " +
                            std::to_string(a.y()) + ")");
  return Vec2(e.y(), -e.x()) / l;
}

double signed_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  return edge_normal(a, b).dot(p - a);
}

double contact_eta(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  return e.dot(p - a) / e.squaredNorm();
}

Overlap overlap(const Vec2& p, const Vec2& a, const Vec2& b) {
  Overlap o;
  o.normal = edge_normal(a, b);
  o.depth = -o.normal.dot(p - a);
  o.eta = std::clamp(contact_eta(p, a, b), 0.0, 1.0);
  o.vector = -o.depth * o.normal;
  return o;
}

std::optional<SweptCrossing> swept_point_edge(const Vec2& p0, const Vec2& p1, const Vec2& a0,
                                              const Vec2& a1, const Vec2& b0, const Vec2& b1,
                                              double tol) {
  // f(s) = (b(s) - a(s)) x (p(s) - a(s)) = -l(s) * signed distance: f < 0 outside.
  const Vec2 e0 = b0 - a0, de = (b1 - a1) - e0;
  const Vec2 w0 = p0 - a0, dw = (p1 - a1) - w0;
  const double A = cross(de, dw);
  const double B = cross(e0, dw) + cross(de, w0);
  const double C = cross(e0, w0);
  const double l0 = e0.norm();
  SEICHE_CHECK(l0 > 0.0, "degenerate boundary edge in the swept test");
  const double d0 = -C / l0;
  if (d0 < -tol) return std::nullopt;  // started inside: this edge was not crossed now

  auto crossing_at = [&](double s) -> std::optional<SweptCrossing> {
    const Vec2 e = e0 + s * de, w = w0 + s * dw;
    const double l2 = e.squaredNorm();
    if (l2 == 0.0) return std::nullopt;
    const double eta = e.dot(w) / l2;
    constexpr double eta_tol = 1e-12;  // a hit exactly at a vertex belongs to both edges
    if (eta < -eta_tol || eta > 1.0 + eta_tol) return std::nullopt;
    SweptCrossing c;
    c.s = s;
    c.eta = std::clamp(eta, 0.0, 1.0);
    const Vec2 n = Vec2(e.y(), -e.x()) / std::sqrt(l2);
    const Vec2 v_rel = (p1 - p0) - ((1.0 - c.eta) * (a1 - a0) + c.eta * (b1 - b0));
    c.approach_speed = std::max(0.0, -n.dot(v_rel));
    return c;
  };

  if (d0 <= 0.0) {
    // On the edge (within tol): a crossing at s = 0 if it ends deeper inside.
    const Vec2 e1 = b1 - a1;
    const double l1 = e1.norm();
    if (l1 == 0.0) return std::nullopt;
    const double d1 = -cross(e1, p1 - a1) / l1;
    if (d1 >= d0) return std::nullopt;
    return crossing_at(0.0);
  }
  std::array<double, 2> roots{};
  const int n_roots = solve_quadratic(A, B, C, roots);
  for (int k = 0; k < n_roots; ++k) {
    const double s = roots[k];
    if (s < 0.0 || s > 1.0) continue;
    // Entering means f increases through zero; a tangency (f' = 0) only grazes.
    if (B + 2.0 * A * s <= 0.0) continue;
    if (auto c = crossing_at(s)) return c;
  }
  return std::nullopt;
}

}  // namespace seiche::coupling
