#pragma once
// Sky light through portals for the path-traced reference: at one path vertex, the portal
// pieces the vertex sees from the room side, clipped to its hemisphere, are sampled by area
// (a piece chosen in proportion to its transmittance × unoccluded form factor), and the
// density of any direction under that strategy is known, for multiple importance sampling with
// the cosine-weighted (BSDF) directions.
#include <vector>

#include "solver/kernels/portal_opening.hpp"
#include "solver/reference/path_sampling.hpp"

namespace imrad {

class PortalSampler {
 public:
  // Prepares the strategy at point x with unit normal n (the hemisphere that receives).
  void prepare(const std::vector<PortalOpening>& portals, const Vec3& x, const Vec3& n);
  void clear() { pieces_ = 0; }
  bool empty() const { return pieces_ == 0; }
  // A unit direction from x towards a uniform point of a chosen piece; the caller gets its
  // density (all pieces on that line counted) from pdf().
  Vec3 sample(double u_piece, double u1, double u2) const;
  // Solid-angle density of `unit_direction` from x under this strategy (0 if no piece is on it).
  double pdf(const Vec3& unit_direction) const;

 private:
  Vec3 x_ = Vec3::Zero();
  std::size_t pieces_ = 0;
  std::vector<SampledPolygon> clipped_;  // the first pieces_ are in use (storage is reused)
  std::vector<double> probability_;
  std::vector<double> cdf_;
};

}  // namespace imrad
