#pragma once
// Visibility by ray casting, behind an interface so the solver can be tested with a mock and
// the BVH library swapped. Implementations are thread-safe for queries.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "solver/geometry/polygon.hpp"

namespace imrad {

// The open segment origin + t·direction, t in (t_near, t_far); direction need not be unit
// (t is then in units of its length).
struct ShadowRay {
  Vec3 origin;
  Vec3 direction;
  double t_near = 0.0;
  double t_far = 1.0;
};

// The nearest surface along a ray: `polygon` indexes the blockers the caster was built from
// (-1 when nothing is hit), `t` in the ray's units, `geometric_normal` unit, of the polygon
// as built (its winding), not flipped towards the ray.
struct RayHit {
  int polygon = -1;
  double t = 0.0;
  Vec3 geometric_normal = Vec3::Zero();
  bool hit() const { return polygon >= 0; }
};

class RayCaster {
 public:
  virtual ~RayCaster() = default;
  // blocked[i] = 1 when something lies on ray i's segment, else 0.
  virtual void occluded(std::span<const ShadowRay> rays, std::span<std::uint8_t> blocked) const = 0;
  bool occluded(const ShadowRay& ray) const {
    std::uint8_t blocked = 0;
    occluded(std::span<const ShadowRay>(&ray, 1), std::span<std::uint8_t>(&blocked, 1));
    return blocked != 0;
  }
  // Closest hit on each ray's segment (t_near, t_far), for path tracing and rendering.
  virtual void intersect(std::span<const ShadowRay> rays, std::span<RayHit> hits) const = 0;
  RayHit intersect(const ShadowRay& ray) const {
    RayHit hit;
    intersect(std::span<const ShadowRay>(&ray, 1), std::span<RayHit>(&hit, 1));
    return hit;
  }
  virtual std::uint64_t rays_cast() const = 0;
  virtual std::uint64_t memory_bytes() const = 0;
};

// One BVH over the given convex polygons (portals already left out by the caller).
std::unique_ptr<RayCaster> make_embree_ray_caster(const std::vector<Polygon>& blockers);

}  // namespace imrad
