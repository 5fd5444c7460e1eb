#include "solver/shooting/escape_estimate.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace imrad {

EscapeEstimate estimate_escape(const EmitterSurfaceTree& tree, const RayCaster& rays,
                               double ray_epsilon_m, double ray_far_m, int rays_per_leaf) {
  EscapeEstimate out;
  const Vec3& n = tree.normal;
  const Vec3 t = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
  const Vec3 b = n.cross(t);
  const int k = std::max(1, static_cast<int>(std::lround(std::sqrt(rays_per_leaf))));
  std::vector<ShadowRay> batch;
  std::vector<std::uint8_t> blocked;
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const EmitterTreeNode& leaf = tree.nodes[i];
    if (leaf.first_child >= 0 || leaf.abs_exitance_lm_m2 <= 0.0) continue;  // signed: a change
    batch.clear();
    // A k × k stratified cosine-weighted set, rotated per leaf (golden angle) to decorrelate.
    const double rotation = 2.399963229728653 * static_cast<double>(i);
    for (int a = 0; a < k; ++a)
      for (int c = 0; c < k; ++c) {
        const double u = (a + 0.5) / k, v = (c + 0.5) / k;
        const double r = std::sqrt(u), phi = 2 * std::numbers::pi * v + rotation;
        const Vec3 d = r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(1 - u) * n;
        batch.push_back(ShadowRay{leaf.centroid, d, ray_epsilon_m, ray_far_m});
      }
    blocked.assign(batch.size(), 0);
    rays.occluded(batch, blocked);
    out.rays += batch.size();
    int escaped = 0;
    for (std::uint8_t x : blocked) escaped += x ? 0 : 1;
    out.escaped_lm +=
        leaf.exitance_lm_m2 * leaf.area_m2 * escaped / static_cast<double>(batch.size());
  }
  return out;
}

}  // namespace imrad
