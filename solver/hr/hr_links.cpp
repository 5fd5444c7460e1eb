#include "solver/hr/hr_links.hpp"

#include <algorithm>
#include <cmath>

#include "solver/kernels/polygon_form_factor.hpp"

namespace imrad {

std::vector<Vec3> hr_sample_points(const HrNode& node) {
  std::vector<Vec3> points = {node.centroid};
  for (const Vec3& v : node.polygon) points.push_back(node.centroid + 0.5 * (v - node.centroid));
  return points;
}

WeightedPoints hr_source_sample_points(const HrNode& node, double spacing_m) {
  WeightedPoints out;
  const std::size_t n = node.polygon.size();
  const double area_m2 = node.area_m2 > 0.0 ? node.area_m2 : 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = node.centroid;
    const Vec3& b = node.polygon[i];
    const Vec3& c = node.polygon[(i + 1) % n];
    const double longest_m = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int m = std::clamp(static_cast<int>(std::ceil(longest_m / spacing_m)), 1, 4);
    const double triangle_m2 = 0.5 * (b - a).cross(c - a).norm();
    const double weight = triangle_m2 / area_m2 / static_cast<double>(m * m);
    const Vec3 u = (b - a) / m, v = (c - a) / m;
    // Upright sub-triangles (i, j) and inverted ones: centroids at thirds.
    for (int i2 = 0; i2 < m; ++i2)
      for (int j = 0; i2 + j < m; ++j) {
        out.points.push_back(a + (i2 + 1.0 / 3.0) * u + (j + 1.0 / 3.0) * v);
        out.weights.push_back(weight);
        if (i2 + j + 1 < m) {
          out.points.push_back(a + (i2 + 2.0 / 3.0) * u + (j + 2.0 / 3.0) * v);
          out.weights.push_back(weight);
        }
      }
  }
  // The vertices, pulled 5% in (off walls that meet there), detect a shadow edge near a
  // corner; weight 0: they steer refinement only.
  for (const Vec3& v : node.polygon) {
    out.points.push_back(node.centroid + 0.95 * (v - node.centroid));
    out.weights.push_back(0.0);
  }
  return out;
}

void evaluate_surface_link(const HrNode& receiver, const Vec3& receiver_normal,
                           const HrNode& source, const Vec3& source_normal, const RayCaster& rays,
                           double ray_epsilon_m, int visibility_rays,
                           HrLink& link) {
  link.form_factor = 0.0f;
  link.visibility = 0.0f;
  // Each must see the other's front: light leaves the source's front and arrives on the
  // receiver's front (HSA: pairs facing away get no link).
  if ((receiver.centroid - source.centroid).dot(source_normal) <= 0.0) return;
  if ((source.centroid - receiver.centroid).dot(receiver_normal) <= 0.0) return;
  const double f = point_polygon_form_factor(receiver.centroid, receiver_normal, source.polygon);
  if (!(f > 0.0)) return;
  link.form_factor = static_cast<float>(f);
  const std::vector<Vec3> a = hr_sample_points(receiver);
  double spread = 0.0;
  for (const Vec3& v : receiver.polygon) {
    const Vec3 probe = receiver.centroid + 0.95 * (v - receiver.centroid);
    spread = std::max(spread, std::abs(point_polygon_form_factor(probe, receiver_normal, source.polygon) - f));
  }
  link.form_factor_spread = static_cast<float>(spread);

  // Visibility: rays between sample points, the receiver's k-th with the source's (k + 1)-th
  // so the rays cross the pair's shadow region rather than run parallel.
  const std::vector<Vec3> b = hr_sample_points(source);
  std::vector<ShadowRay> batch;
  batch.reserve(static_cast<std::size_t>(visibility_rays));
  for (int k = 0; k < visibility_rays; ++k) {
    const Vec3& p = a[static_cast<std::size_t>(k) % a.size()];
    const Vec3& q = b[static_cast<std::size_t>(k + 1) % b.size()];
    const Vec3 d = q - p;
    const double length = d.norm();
    if (length <= 2.0 * ray_epsilon_m) continue;
    const double eps = ray_epsilon_m / length;
    batch.push_back(ShadowRay{p, d, eps, 1.0 - eps});
  }
  if (batch.empty()) {
    link.visibility = 1.0f;
    return;
  }
  std::vector<std::uint8_t> blocked(batch.size());
  rays.occluded(batch, blocked);
  const auto open = static_cast<double>(std::count(blocked.begin(), blocked.end(), 0));
  link.visibility = static_cast<float>(open / static_cast<double>(batch.size()));
}

}  // namespace imrad
