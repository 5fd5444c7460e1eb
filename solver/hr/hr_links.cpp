#include "solver/hr/hr_links.hpp"

#include <algorithm>
#include <cmath>

#include "solver/kernels/polygon_form_factor.hpp"

namespace imrad {
namespace {
// hr_source_sample_points with this spacing puts one point in each centroid-fan triangle.
constexpr double kOneSamplePerTriangle_m = 1e300;

// The centroid and the vertices pulled halfway towards it.
std::vector<Vec3> sample_points(const Polygon& polygon) {
  const Vec3 centroid = polygon_centroid(polygon);
  std::vector<Vec3> points = {centroid};
  for (const Vec3& v : polygon) points.push_back(centroid + 0.5 * (v - centroid));
  return points;
}
}  // namespace

std::vector<Vec3> hr_sample_points(const HrNode& node) {
  return sample_points(node.polygon);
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
                           double ray_epsilon_m, int visibility_rays, HrLink& link) {
  link.form_factor = 0.0f;
  link.visibility = 0.0f;
  // Light leaves the source's front and arrives on the receiver's front (HSA: pairs facing
  // away get no link). Only the part of each node in front of the other's plane takes part: a
  // floor node reaching under a table leg lies partly behind the leg's face, and that part
  // must neither count in F nor draw shadow rays (they would end inside the leg).
  const Polygon source_front = clip_by_plane(source.polygon, receiver.centroid, receiver_normal);
  const Polygon receiver_front = clip_by_plane(receiver.polygon, source.centroid, source_normal);
  if (source_front.size() < 3 || receiver_front.size() < 3) return;
  if (!(polygon_area(source_front) > 0.0) || !(polygon_area(receiver_front) > 0.0)) return;
  const auto in_front_of_source = [&](const Vec3& x) {
    return (x - source.centroid).dot(source_normal) > 0.0;
  };
  // F_qp as the mean of Lambert's point-to-polygon factor over the receiver (HSA's F is the
  // receiver-area average): the centroid rule on the receiver's centroid-fan triangles, exact
  // for a linear integrand, where one value at the centroid is 5% low for two unit squares
  // meeting at a right angle; points behind the source's plane see its back (F = 0). The
  // spread is the largest deviation from that mean of F at these points and at the vertices
  // pulled 5% in (weight 0).
  const WeightedPoints quadrature = hr_source_sample_points(receiver, kOneSamplePerTriangle_m);
  std::vector<double> values(quadrature.points.size(), 0.0);
  double f = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!in_front_of_source(quadrature.points[i])) continue;
    values[i] = point_polygon_form_factor(quadrature.points[i], receiver_normal, source_front);
    f += quadrature.weights[i] * values[i];
  }
  if (!(f > 0.0)) return;
  link.form_factor = static_cast<float>(f);
  double spread = 0.0;
  for (const double v : values) spread = std::max(spread, std::abs(v - f));
  link.form_factor_spread = static_cast<float>(spread);
  const std::vector<Vec3> a = sample_points(receiver_front);

  // Visibility: rays between sample points, the receiver's k-th with the source's (k + 1)-th
  // so the rays cross the pair's shadow region rather than run parallel.
  const std::vector<Vec3> b = sample_points(source_front);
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
