#include "solver/reference/path_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/geometry/polygon_split.hpp"

namespace imrad {

DirectionFrame::DirectionFrame(const Vec3& unit_n) : n(unit_n) {
  // Duff et al., "Building an orthonormal basis, revisited" (JCGT 2017): branchless, exact.
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double c = n.x() * n.y() * a;
  t = Vec3(1.0 + sign * n.x() * n.x() * a, sign * c, -sign * n.x());
  b = Vec3(c, sign + n.y() * n.y() * a, -n.y());
}

Vec3 sample_cosine_hemisphere(const DirectionFrame& frame, double u1, double u2) {
  const double r = std::sqrt(u1);
  const double phi = 2.0 * std::numbers::pi * u2;
  return frame.to_world(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u1)));
}

Vec3 sample_uniform_cone(const DirectionFrame& frame, double cos_max, double u1, double u2) {
  const double cos_theta = 1.0 - u1 * (1.0 - cos_max);
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  const double phi = 2.0 * std::numbers::pi * u2;
  return frame.to_world(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
}

SampledPolygon prepare_polygon(Polygon polygon) {
  SampledPolygon p;
  p.normal = polygon_normal(polygon);
  double sum = 0.0;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    sum += std::abs(signed_area(polygon[0], polygon[i], polygon[i + 1], p.normal));
    p.fan_cdf.push_back(sum);
  }
  p.area_m2 = sum;
  p.edge_tolerance_m = 1e-9 * (1.0 + polygon_diameter(polygon));
  p.polygon = std::move(polygon);
  return p;
}

Vec3 sample_polygon_point(const SampledPolygon& p, double u1, double u2) {
  // Pick a fan triangle by area with u1, reuse what is left of u1 inside it (still uniform).
  const double target = u1 * p.area_m2;
  const auto it = std::upper_bound(p.fan_cdf.begin(), p.fan_cdf.end(), target);
  const std::size_t i =
      std::min<std::size_t>(static_cast<std::size_t>(it - p.fan_cdf.begin()), p.fan_cdf.size() - 1);
  const double low = i == 0 ? 0.0 : p.fan_cdf[i - 1];
  const double width = p.fan_cdf[i] - low;
  const double v = width > 0.0 ? std::clamp((target - low) / width, 0.0, 1.0) : 0.5;
  // Uniform point in a triangle (Turk, Graphics Gems 1990): a = 1 − √v, b = (1 − u2) √v.
  const double s = std::sqrt(v);
  const Vec3& a = p.polygon[0];
  const Vec3& b = p.polygon[i + 1];
  const Vec3& c = p.polygon[i + 2];
  return (1.0 - s) * a + s * (1.0 - u2) * b + s * u2 * c;
}

double ray_polygon_distance(const SampledPolygon& p, const Vec3& origin,
                            const Vec3& unit_direction) {
  if (p.polygon.size() < 3) return -1.0;
  const double along = p.normal.dot(unit_direction);
  if (std::abs(along) < 1e-14) return -1.0;
  const double t = p.normal.dot(p.polygon[0] - origin) / along;
  if (!(t > 0.0)) return -1.0;
  const Vec3 hit = origin + t * unit_direction;
  return contains_point(p.polygon, p.normal, hit, p.edge_tolerance_m) ? t : -1.0;
}

}  // namespace imrad
