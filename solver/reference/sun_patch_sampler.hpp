#pragma once
// The sun's patches for the path-traced reference (docs/maintainer/reference.md): for one direction
// d inside the sun's disc, the parallel beam entering through the portals is sampled uniformly in
// its cross-section (a portal piece chosen ∝ A_w |n_w·d|, a uniform point on it); traced along
// −d into the room, the beam's first hits are the sunlit points. A point y with normal n_y is
// reached with area density (entries) · (n_y·d) / Σ A_w |n_w·d|, since dA_y (n_y·d) = dA_w
// |n_w·d| for parallel rays; that density is what multiple importance sampling needs.
#include <vector>

#include "solver/kernels/portal_opening.hpp"
#include "solver/reference/path_sampling.hpp"

namespace imrad {

class SunPatchSampler {
 public:
  SunPatchSampler() = default;
  explicit SunPatchSampler(const std::vector<PortalOpening>& portals);

  bool empty() const { return pieces_.empty(); }
  // The beam's cross-section Σ A_w |n_w·d| (m²) over the pieces the sun along the unit
  // direction d (towards the sun) enters through: n_w·d < 0, n_w pointing into the room.
  double beam_area_m2(const Vec3& d) const;
  // A uniform point of the beam's cross-section on its entry piece (beam_area_m2(d) > 0).
  Vec3 sample(const Vec3& d, double u_piece, double u1, double u2) const;
  // Distinct entry pieces the ray y + t d, t > t_near, passes through (coincident hits, as on
  // the shared edge of two pieces of one window, count once): how many beam samples reach y.
  // `hits` is working storage.
  int entries(const Vec3& y, const Vec3& d, double t_near, std::vector<double>& hits) const;
  // Area density at y (unit normal n_y) of the sampled beam's first hits, given that the ray
  // from y towards d is unoccluded: entries · (n_y·d) / beam_area_m2(d); 0 if none.
  double area_density(const Vec3& y, const Vec3& n_y, const Vec3& d, double t_near,
                      std::vector<double>& hits) const;

 private:
  struct Piece {
    SampledPolygon shape;
    Vec3 inward = Vec3::UnitZ();  // the portal's normal, into the room
  };
  std::vector<Piece> pieces_;
};

}  // namespace imrad
