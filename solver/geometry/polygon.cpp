#include "solver/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>

namespace imrad {

Vec3 newell_vector(const Polygon& polygon) {
  Vec3 n = Vec3::Zero();
  const std::size_t count = polygon.size();
  for (std::size_t i = 0; i < count; ++i) n += polygon[i].cross(polygon[(i + 1) % count]);
  return n;
}

double polygon_area(const Polygon& polygon) {
  return 0.5 * newell_vector(polygon).norm();
}

Vec3 polygon_normal(const Polygon& polygon) {
  const Vec3 n = newell_vector(polygon);
  const double length = n.norm();
  return length > 0.0 ? Vec3(n / length) : Vec3(Vec3::Zero());
}

Vec3 polygon_centroid(const Polygon& polygon) {
  // Fan of triangles from vertex 0, weighted by signed area along the normal.
  const Vec3 n = polygon_normal(polygon);
  Vec3 weighted = Vec3::Zero();
  double total = 0.0;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    const double a = 0.5 * (polygon[i] - polygon[0]).cross(polygon[i + 1] - polygon[0]).dot(n);
    weighted += a * (polygon[0] + polygon[i] + polygon[i + 1]) / 3.0;
    total += a;
  }
  if (total == 0.0) {
    Vec3 mean = Vec3::Zero();
    for (const Vec3& v : polygon) mean += v;
    return mean / static_cast<double>(std::max<std::size_t>(1, polygon.size()));
  }
  return weighted / total;
}

double planarity_deviation(const Polygon& polygon) {
  const Vec3 n = polygon_normal(polygon);
  if (n.isZero()) return 0.0;
  Vec3 mean = Vec3::Zero();
  for (const Vec3& v : polygon) mean += v;
  mean /= static_cast<double>(polygon.size());
  double deviation = 0.0;
  for (const Vec3& v : polygon) deviation = std::max(deviation, std::abs(n.dot(v - mean)));
  return deviation;
}

double polygon_diameter(const Polygon& polygon) {
  double d2 = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    for (std::size_t j = i + 1; j < polygon.size(); ++j)
      d2 = std::max(d2, (polygon[i] - polygon[j]).squaredNorm());
  return std::sqrt(d2);
}

bool is_convex(const Polygon& polygon, const Vec3& normal) {
  const std::size_t count = polygon.size();
  if (count < 3) return false;
  const double scale = polygon_diameter(polygon);
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3& a = polygon[i];
    const Vec3& b = polygon[(i + 1) % count];
    const Vec3& c = polygon[(i + 2) % count];
    if ((b - a).cross(c - b).dot(normal) < -1e-12 * scale * scale) return false;
  }
  return true;
}

Polygon clip_by_plane(const Polygon& polygon, const Vec3& plane_point, const Vec3& plane_normal) {
  Polygon out;
  const std::size_t count = polygon.size();
  out.reserve(count + 1);
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3& a = polygon[i];
    const Vec3& b = polygon[(i + 1) % count];
    const double da = plane_normal.dot(a - plane_point);
    const double db = plane_normal.dot(b - plane_point);
    if (da >= 0.0) out.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) {
      const double t = da / (da - db);
      out.push_back(a + t * (b - a));
    }
  }
  return out;
}

}  // namespace imrad
