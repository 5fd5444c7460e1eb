#include "solver/mesh/candidate_samples.hpp"

#include <algorithm>

#include "solver/geometry/polygon_split.hpp"

namespace imrad {
namespace {

double radical_inverse(unsigned index, unsigned base) {
  double result = 0.0, f = 1.0 / base;
  while (index > 0) {
    result += f * (index % base);
    index /= base;
    f /= base;
  }
  return result;
}

}  // namespace

std::vector<Vec3> candidate_samples(const Polygon& polygon, const Vec3& normal, int attempts) {
  std::vector<Vec3> out;
  if (polygon.size() < 3) return out;
  Vec3 e1 = (polygon[1] - polygon[0]).normalized();
  const Vec3 e2 = normal.cross(e1);
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const Vec3& p : polygon) {
    const Vec3 d = p - polygon[0];
    u0 = std::min(u0, d.dot(e1));
    u1 = std::max(u1, d.dot(e1));
    v0 = std::min(v0, d.dot(e2));
    v1 = std::max(v1, d.dot(e2));
  }
  const double tolerance = -1e-9 * polygon_diameter(polygon);  // strictly inside
  for (int k = 1; k <= attempts; ++k) {
    const double u = u0 + radical_inverse(static_cast<unsigned>(k), 2) * (u1 - u0);
    const double v = v0 + radical_inverse(static_cast<unsigned>(k), 3) * (v1 - v0);
    const Vec3 p = polygon[0] + u * e1 + v * e2;
    if (contains_point(polygon, normal, p, tolerance)) out.push_back(p);
  }
  return out;
}

}  // namespace imrad
