#include "solver/kernels/luminaire_kernel.hpp"

#include <vector>

namespace imrad {

void luminaire_illuminance(const PointLuminaire& luminaire, std::span<const Vec3> points,
                           const Vec3& normal, const RayCaster& rays, double shadow_ray_epsilon_m,
                           std::span<double> out_lux, std::uint64_t& shadow_rays) {
  std::vector<ShadowRay> shadow;
  std::vector<std::size_t> which;
  shadow.reserve(points.size());
  which.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    out_lux[i] = 0.0;
    const Vec3 to_luminaire = luminaire.position - points[i];
    const double d2 = to_luminaire.squaredNorm();
    if (d2 <= 0.0) continue;
    const double d = std::sqrt(d2);
    const double cos_receiver = normal.dot(to_luminaire) / d;
    if (cos_receiver <= 0.0) continue;
    const PhotometricAngles angles = luminaire.frame.angles_of(-to_luminaire);
    const double candela = luminaire.distribution.candela(angles.c_deg, angles.gamma_deg);
    if (candela <= 0.0) continue;
    // Inverse-square law with Lambert's cosine: E = I cos θ / d².
    out_lux[i] = candela * cos_receiver / d2;
    shadow.push_back(
        ShadowRay{points[i], to_luminaire / d, shadow_ray_epsilon_m, d - shadow_ray_epsilon_m});
    which.push_back(i);
  }
  if (shadow.empty()) return;
  std::vector<std::uint8_t> blocked(shadow.size());
  rays.occluded(shadow, blocked);
  shadow_rays += shadow.size();
  for (std::size_t k = 0; k < which.size(); ++k)
    if (blocked[k]) out_lux[which[k]] = 0.0;
}

double max_lit_gamma_deg(const IntensityDistribution& distribution) {
  const PhotometricData& data = distribution.data();
  double max_gamma = 0.0;
  const std::size_t ng = data.gamma_deg.size();
  for (std::size_t ic = 0; ic < data.c_deg.size(); ++ic)
    for (std::size_t ig = 0; ig < ng; ++ig)
      if (data.at(ic, ig) > 0.0)
        // The interpolant is non-zero up to the next tabulated angle (0 beyond the table).
        max_gamma = std::max(max_gamma, ig + 1 < ng ? data.gamma_deg[ig + 1] : data.gamma_deg[ig]);
  return std::min(max_gamma, 180.0);
}

}  // namespace imrad
