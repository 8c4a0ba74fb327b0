// Plane geometry shared by every part (geometry.h).
#include "seiche/core/geometry.h"

namespace seiche {

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double len2 = e.squaredNorm();
  double s = len2 > 0.0 ? (p - a).dot(e) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return (p - (a + s * e)).norm();
}

double polygon_signed_area(const std::vector<Vec2>& v) {
  double area2 = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) area2 += cross(v[i], v[(i + 1) % v.size()]);
  return 0.5 * area2;
}

bool point_in_boundary(const Vec2& p, const std::vector<Vec2>& points,
                       const std::vector<std::pair<int, int>>& edges) {
  int winding = 0;
  for (const auto& [ia, ib] : edges) winding += winding_crossing(p, points[ia], points[ib]);
  return winding != 0;
}

namespace {
std::vector<std::pair<int, int>> loop_edges(std::size_t n) {
  std::vector<std::pair<int, int>> e;
  e.reserve(n);
  for (std::size_t i = 0; i < n; ++i) e.emplace_back(static_cast<int>(i), static_cast<int>((i + 1) % n));
  return e;
}
}  // namespace

bool point_in_polygon(const Vec2& p, const std::vector<Vec2>& polygon) {
  return point_in_boundary(p, polygon, loop_edges(polygon.size()));
}

bool polygons_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  const std::size_t na = a.size(), nb = b.size();
  if (na < 3 || nb < 3) return false;
  for (std::size_t i = 0; i < na; ++i)
    for (std::size_t j = 0; j < nb; ++j)
      if (segments_intersect(a[i], a[(i + 1) % na], b[j], b[(j + 1) % nb])) return true;
  return point_in_polygon(a[0], b) || point_in_polygon(b[0], a);
}

}  // namespace seiche
