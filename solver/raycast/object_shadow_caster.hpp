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

// The scene with the object: blocked by the rest or by the object (the object's BVH only for
// rays that meet its boxes).
class SceneWithObjectCaster final : public RayCaster {
 public:
  SceneWithObjectCaster(const RayCaster& object, const RayCaster& rest, const BoxSet& boxes)
      : object_(object), rest_(rest), boxes_(boxes) {}
  using RayCaster::intersect;
  using RayCaster::occluded;
  void occluded(std::span<const ShadowRay> rays, std::span<std::uint8_t> blocked) const override;
  // Closest hits are not needed by the kernels that use it: throws std::logic_error.
  void intersect(std::span<const ShadowRay> rays, std::span<RayHit> hits) const override;
  std::uint64_t rays_cast() const override { return 0; }
  std::uint64_t memory_bytes() const override { return 0; }

 private:
  const RayCaster& object_;
  const RayCaster& rest_;
  const BoxSet& boxes_;
};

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
  const BoxSet& boxes() const { return boxes_; }
  // Kernels whose sampling follows the rays' answers (visible_form_factor splits where they
  // disagree) take the difference of two gathers instead: the scene without the object and
  // the scene with it.
  const RayCaster& rest() const { return rest_; }
  const RayCaster& with_object() const { return with_object_; }

 private:
  const RayCaster& object_;
  const RayCaster& rest_;
  BoxSet boxes_;
  SceneWithObjectCaster with_object_{object_, rest_, boxes_};
  mutable std::atomic<std::uint64_t> rays_cast_{0};
};

}  // namespace imrad
