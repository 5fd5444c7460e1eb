#pragma once
// Visibility for the light an object takes away or gives back (the difference a remove, add
// or move makes to one layer's light, gathered alone): a segment counts as clear exactly when
// the object cuts it and nothing else does. With the same kernels, the light gathered through
// it is the light a gather in the scene without the object gets and one with it does not.
#include <atomic>
#include <span>
#include <vector>

#include "solver/geometry/shaft.hpp"
#include "solver/raycast/ray_caster.hpp"

namespace imrad {

class ObjectShadowCaster final : public RayCaster {
 public:
  // `object`: the object's surfaces alone; `rest`: the scene without the object; `boxes`
  // bound the object (rays missing them are not cast at all).
  ObjectShadowCaster(const RayCaster& object, const RayCaster& rest, std::vector<Box3> boxes);

  using RayCaster::intersect;
  using RayCaster::occluded;
  // blocked[i] = 0 when the object cuts ray i and the rest does not, else 1.
  void occluded(std::span<const ShadowRay> rays, std::span<std::uint8_t> blocked) const override;
  // Closest hits mean nothing here: throws std::logic_error.
  void intersect(std::span<const ShadowRay> rays, std::span<RayHit> hits) const override;
  // Rays cast against either BVH (one ray tested against both counts twice).
  std::uint64_t rays_cast() const override { return rays_cast_.load(std::memory_order_relaxed); }
  std::uint64_t memory_bytes() const override { return 0; }
  std::span<const Box3> boxes() const { return boxes_; }

 private:
  const RayCaster& object_;
  const RayCaster& rest_;
  std::vector<Box3> boxes_;
  Box3 hull_;  // of the boxes
  mutable std::atomic<std::uint64_t> rays_cast_{0};
};

}  // namespace imrad
