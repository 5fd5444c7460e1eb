#pragma once
// Whole-pair visibility culling by one occluder: when a convex blocker polygon meets every
// segment between two convex polygons, no light passes between them (the far side of a wall,
// the room next door), and no shadow ray needs to be cast to know it.
#include <cstddef>
#include <vector>

#include "solver/geometry/polygon.hpp"

namespace imrad {

class OccluderCulling {
 public:
  // The `max_occluders` largest of `blockers` are tried (large walls are what separates
  // rooms; the test is linear in the count). `tolerance_m`: how far outside an occluder's
  // edge a crossing may lie and still count as blocked (the ray offset: rays that close to a
  // polygon's edge are at the precision of the ray caster anyway).
  OccluderCulling(const std::vector<Polygon>& blockers, double tolerance_m,
                  std::size_t max_occluders = 64);

  // Whether every segment from a point of `a` to a point of `b` (convex polygons, a single
  // point allowed) crosses one occluder. Exact for the occluders tried (false when unsure).
  bool separates(const Polygon& a, const Polygon& b) const;
  // Every piece of `a` against every piece of `b` (each pair may use its own occluder).
  bool separates_all(const std::vector<Polygon>& a, const std::vector<Polygon>& b) const;

 private:
  struct Occluder {
    Vec3 normal;
    double offset = 0.0;             // normal · x = offset on the plane
    std::vector<Vec3> edge_normals;  // in the plane, pointing out of the polygon
    std::vector<double> edge_offsets;
  };
  bool blocks(const Occluder& o, const Polygon& a, const Polygon& b) const;

  std::vector<Occluder> occluders_;
  double tolerance_m_;
};

}  // namespace imrad
