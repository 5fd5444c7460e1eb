#include "viz/render/polygon_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace imrad {
namespace {

struct Planar {
  double x, y;
};

// Twice the signed area of triangle (a, b, c), positive when counter-clockwise.
double twice_area(const Planar& a, const Planar& b, const Planar& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

}  // namespace

double interpolate_on_polygon(const Polygon& polygon, const Vec3& normal,
                              std::span<const double> values, const Vec3& point) {
  const std::size_t n = polygon.size();
  if (n == 0 || values.size() != n) return 0.0;
  if (n == 1) return values[0];

  // Coordinates in the polygon's plane, relative to the point: (u, w, normal) right-handed.
  const Vec3 helper = std::abs(normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = normal.cross(helper).normalized();
  const Vec3 w = normal.cross(u);
  std::vector<Planar> all(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = polygon[i] - point;
    all[i] = {d.dot(u), d.dot(w)};
  }
  const auto nearest_value = [&] {
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < n; ++i) {
      if (std::hypot(all[i].x, all[i].y) < std::hypot(all[nearest].x, all[nearest].y)) nearest = i;
    }
    return values[nearest];
  };
  if (n == 2) {  // a degenerate cell: along the segment
    const double dx = all[1].x - all[0].x, dy = all[1].y - all[0].y;
    const double length2 = dx * dx + dy * dy;
    const double t =
        length2 > 0.0 ? std::clamp(-(all[0].x * dx + all[0].y * dy) / length2, 0.0, 1.0) : 0.0;
    return (1.0 - t) * values[0] + t * values[1];
  }

  // The corners where the polygon turns (a vertex on a straight edge has weight 0 in the
  // limit, and would make the product form vanish along that edge).
  std::vector<Planar> s;
  std::vector<double> v, corner;
  // In units of the longest edge, so that products of m − 1 areas stay far from underflow.
  double extent = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    extent = std::max(extent, std::hypot(all[next].x - all[i].x, all[next].y - all[i].y));
  }
  if (!(extent > 0.0)) return values[0];
  for (Planar& p : all) p = {p.x / extent, p.y / extent};
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n, next = (i + 1) % n;
    if (std::abs(twice_area(all[prev], all[i], all[next])) > 1e-12) {  // either winding
      s.push_back(all[i]);
      v.push_back(values[i]);
    }
  }
  const std::size_t m = s.size();
  if (m < 3) return nearest_value();  // no area
  // C_i: twice the area of the corner triangle at vertex i, between its kept neighbours.
  for (std::size_t i = 0; i < m; ++i)
    corner.push_back(twice_area(s[(i + m - 1) % m], s[i], s[(i + 1) % m]));
  // A_j: twice the area of (point, s_j, s_{j+1}); the point is the origin.
  const Planar origin{0.0, 0.0};
  std::vector<double> edge_area(m);
  for (std::size_t j = 0; j < m; ++j) edge_area[j] = twice_area(origin, s[j], s[(j + 1) % m]);

  double weight_sum = 0.0, value_sum = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    double weight = corner[i];
    const std::size_t before = (i + m - 1) % m;  // edges i−1 and i meet at vertex i
    for (std::size_t j = 0; j < m; ++j) {
      if (j != before && j != i) weight *= edge_area[j];
    }
    weight_sum += weight;
    value_sum += weight * v[i];
  }
  if (std::abs(weight_sum) > 0.0 && std::isfinite(value_sum / weight_sum)) {
    return value_sum / weight_sum;
  }
  // Far outside, the weights can cancel; the nearest vertex is then the honest answer.
  return nearest_value();
}

}  // namespace imrad
