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

double cross(const Planar& a, const Planar& b) {
  return a.x * b.y - a.y * b.x;
}
double dot(const Planar& a, const Planar& b) {
  return a.x * b.x + a.y * b.y;
}

}  // namespace

double interpolate_on_polygon(const Polygon& polygon, const Vec3& normal,
                              std::span<const double> values, const Vec3& point) {
  const std::size_t n = polygon.size();
  if (n == 0 || values.size() != n) return 0.0;
  if (n == 1) return values[0];

  // An orthonormal basis (u, w) of the polygon's plane.
  const Vec3 helper = std::abs(normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = normal.cross(helper).normalized();
  const Vec3 w = normal.cross(u);
  std::vector<Planar> s(n);
  std::vector<double> r(n);
  double size = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = polygon[i] - point;
    s[i] = {d.dot(u), d.dot(w)};
    r[i] = std::hypot(s[i].x, s[i].y);
    size = std::max(size, r[i]);
  }
  const double eps = 1e-12 * size;
  for (std::size_t i = 0; i < n; ++i) {
    if (r[i] <= eps) return values[i];  // on a vertex
  }

  // tan(α_i / 2) of the signed angle α_i at the point between vertices i and i+1.
  std::vector<double> tan_half(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double a = cross(s[i], s[j]), d = dot(s[i], s[j]);
    if (std::abs(a) <= 1e-12 * r[i] * r[j] && d < 0.0) {
      return (r[j] * values[i] + r[i] * values[j]) / (r[i] + r[j]);  // on edge i
    }
    // sin α / (1 + cos α) and (1 − cos α) / sin α are equal; each is exact where the other
    // cancels.
    tan_half[i] = d >= 0.0 ? a / (r[i] * r[j] + d) : (r[i] * r[j] - d) / a;
  }
  double weight_sum = 0.0, value_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double weight = (tan_half[(i + n - 1) % n] + tan_half[i]) / r[i];
    weight_sum += weight;
    value_sum += weight * values[i];
  }
  if (std::abs(weight_sum) > 0.0 && std::isfinite(value_sum / weight_sum)) {
    return value_sum / weight_sum;
  }
  // Far outside, signed weights can cancel; the nearest vertex is then the honest answer.
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < n; ++i) nearest = r[i] < r[nearest] ? i : nearest;
  return values[nearest];
}

}  // namespace imrad
