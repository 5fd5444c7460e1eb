#include "solver/shooting/escape_estimate.hpp"

#include <algorithm>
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

EscapeEstimate estimate_escape(const PointLuminaire& luminaire, const RayCaster& rays,
                               double ray_epsilon_m, double ray_far_m, int rays_per_axis) {
  EscapeEstimate out;
  const double flux_lm = luminaire.distribution.total_flux_lm();
  if (flux_lm <= 0.0) return out;
  const int k = std::max(1, rays_per_axis);
  std::vector<ShadowRay> batch;
  std::vector<double> weight;
  for (int a = 0; a < k; ++a) {
    // Equal solid angle per cell: cos γ uniform in [-1, 1], C uniform.
    const double gamma_deg = std::acos(1.0 - 2.0 * (a + 0.5) / k) * 180.0 / std::numbers::pi;
    if (gamma_deg > luminaire.max_lit_gamma_deg) continue;
    for (int c = 0; c < k; ++c) {
      const double c_deg = 360.0 * (c + 0.5) / k;
      const double candela = luminaire.distribution.candela(c_deg, gamma_deg);
      if (candela <= 0.0) continue;
      batch.push_back(ShadowRay{luminaire.position, luminaire.frame.direction_of(c_deg, gamma_deg),
                                ray_epsilon_m, ray_far_m});
      weight.push_back(candela);
    }
  }
  std::vector<std::uint8_t> blocked(batch.size(), 0);
  rays.occluded(batch, blocked);
  out.rays = batch.size();
  double all = 0.0, escaped = 0.0;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    all += weight[i];
    if (!blocked[i]) escaped += weight[i];
  }
  if (all > 0.0) out.escaped_lm = flux_lm * escaped / all;
  return out;
}

}  // namespace imrad
