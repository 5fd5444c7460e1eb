#include "solver/reference/sun_patch_sampler.hpp"

#include <algorithm>
#include <cmath>

namespace imrad {
namespace {

// The projected area of a piece across the beam towards d, when the beam enters through it.
double entry_area_m2(const SampledPolygon& shape, const Vec3& inward, const Vec3& d) {
  const double along = inward.dot(d);
  return along < 0.0 ? shape.area_m2 * -along : 0.0;
}

}  // namespace

SunPatchSampler::SunPatchSampler(const std::vector<PortalOpening>& portals) {
  for (const PortalOpening& portal : portals) {
    if (portal.polygon.size() < 3 || !(portal.transmittance > 0.0)) continue;
    Piece piece{prepare_polygon(portal.polygon), portal.normal};
    if (piece.shape.area_m2 > 0.0) pieces_.push_back(std::move(piece));
  }
}

double SunPatchSampler::beam_area_m2(const Vec3& d) const {
  double sum = 0.0;
  for (const Piece& p : pieces_) sum += entry_area_m2(p.shape, p.inward, d);
  return sum;
}

Vec3 SunPatchSampler::sample(const Vec3& d, double u_piece, double u1, double u2) const {
  const double target = u_piece * beam_area_m2(d);
  double sum = 0.0;
  std::size_t chosen = pieces_.size();
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const double a = entry_area_m2(pieces_[i].shape, pieces_[i].inward, d);
    if (!(a > 0.0)) continue;
    chosen = i;  // the last entry piece, should rounding leave target above the sum
    sum += a;
    if (target < sum) break;
  }
  return sample_polygon_point(pieces_[std::min(chosen, pieces_.size() - 1)].shape, u1, u2);
}

int SunPatchSampler::entries(const Vec3& y, const Vec3& d, double t_near,
                             std::vector<double>& hits) const {
  hits.clear();
  for (const Piece& p : pieces_) {
    if (!(entry_area_m2(p.shape, p.inward, d) > 0.0)) continue;
    const double t = ray_polygon_distance(p.shape, y, d);
    if (t > t_near) hits.push_back(t);
  }
  std::sort(hits.begin(), hits.end());
  int count = 0;
  double previous = -1.0;
  for (const double t : hits) {
    // cross_portals' rule: hits closer than 1e-9 (1 + t) are one crossing.
    if (count > 0 && t - previous <= 1e-9 * (1.0 + std::abs(t))) continue;
    ++count;
    previous = t;
  }
  return count;
}

double SunPatchSampler::area_density(const Vec3& y, const Vec3& n_y, const Vec3& d, double t_near,
                                     std::vector<double>& hits) const {
  const double cos_y = n_y.dot(d);
  if (!(cos_y > 0.0)) return 0.0;
  const double beam = beam_area_m2(d);
  if (!(beam > 0.0)) return 0.0;
  const int count = entries(y, d, t_near, hits);
  return count > 0 ? static_cast<double>(count) * cos_y / beam : 0.0;
}

}  // namespace imrad
