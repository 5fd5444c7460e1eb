#include "solver/reference/portal_sampler.hpp"

#include <algorithm>

#include "solver/kernels/polygon_form_factor.hpp"

namespace imrad {

void PortalSampler::prepare(const std::vector<PortalOpening>& portals, const Vec3& x,
                            const Vec3& n) {
  x_ = x;
  pieces_ = 0;
  double total = 0.0;
  for (const PortalOpening& portal : portals) {
    // Sampled from its room side only (sky_kernel's rule); light arriving from the other
    // side is left to the cosine-weighted directions.
    if (portal.polygon.size() < 3 || portal.transmittance <= 0.0 ||
        portal.normal.dot(x - portal.polygon[0]) <= 0.0)
      continue;
    Polygon visible = clip_by_plane(portal.polygon, x, n);
    if (visible.size() < 3) continue;
    const double weight = portal.transmittance * point_polygon_form_factor(x, n, visible);
    if (!(weight > 0.0)) continue;
    if (clipped_.size() <= pieces_) {
      clipped_.emplace_back();
      probability_.push_back(0.0);
      cdf_.push_back(0.0);
    }
    clipped_[pieces_] = prepare_polygon(std::move(visible));
    if (!(clipped_[pieces_].area_m2 > 0.0)) continue;
    total += weight;
    probability_[pieces_] = weight;
    cdf_[pieces_] = total;
    ++pieces_;
  }
  for (std::size_t i = 0; i < pieces_; ++i) {
    probability_[i] /= total;
    cdf_[i] /= total;
  }
}

Vec3 PortalSampler::sample(double u_piece, double u1, double u2) const {
  const auto end = cdf_.begin() + static_cast<std::ptrdiff_t>(pieces_);
  const std::size_t i = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(cdf_.begin(), end, u_piece) - cdf_.begin()),
      pieces_ - 1);
  return (sample_polygon_point(clipped_[i], u1, u2) - x_).normalized();
}

double PortalSampler::pdf(const Vec3& unit_direction) const {
  double density = 0.0;
  for (std::size_t i = 0; i < pieces_; ++i) {
    const SampledPolygon& piece = clipped_[i];
    const double t = ray_polygon_distance(piece, x_, unit_direction);
    if (t <= 0.0) continue;
    // Area density 1/A turned into solid angle: dA = t² dω / |cos θ_portal|.
    const double cos_portal = std::abs(piece.normal.dot(unit_direction));
    if (cos_portal > 0.0) density += probability_[i] * t * t / (piece.area_m2 * cos_portal);
  }
  return density;
}

}  // namespace imrad
