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

void evaluate_surface_link(const HrNode& receiver, const Vec3& receiver_normal,
                           const HrNode& source, const Vec3& source_normal, const RayCaster& rays,
                           double ray_epsilon_m, int visibility_rays, bool with_spread,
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
  if (with_spread) {
    double spread = 0.0;
    for (std::size_t i = 1; i < a.size(); ++i)
      spread = std::max(spread, std::abs(point_polygon_form_factor(a[i], receiver_normal, source.polygon) - f));
    link.form_factor_spread = static_cast<float>(spread);
  }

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
