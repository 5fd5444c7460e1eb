#include "solver/raycast/object_shadow_caster.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

namespace imrad {

void SceneWithObjectCaster::occluded(std::span<const ShadowRay> rays,
                                     std::span<std::uint8_t> blocked) const {
  rest_.occluded(rays, blocked);
  constexpr std::size_t kBatch = 64;
  std::array<ShadowRay, kBatch> batch;
  std::array<std::size_t, kBatch> where;
  std::array<std::uint8_t, kBatch> hit;
  std::size_t n = 0;
  const auto flush = [&] {
    object_.occluded(std::span<const ShadowRay>(batch.data(), n),
                     std::span<std::uint8_t>(hit.data(), n));
    for (std::size_t k = 0; k < n; ++k) blocked[where[k]] = hit[k];
    n = 0;
  };
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (blocked[i] ||
        !boxes_.segment_meets(rays[i].origin, rays[i].direction, rays[i].t_near, rays[i].t_far))
      continue;
    batch[n] = rays[i];
    where[n++] = i;
    if (n == kBatch) flush();
  }
  if (n > 0) flush();
}

void SceneWithObjectCaster::intersect(std::span<const ShadowRay>, std::span<RayHit>) const {
  throw std::logic_error("SceneWithObjectCaster answers occlusion only");
}

ObjectShadowCaster::ObjectShadowCaster(const RayCaster& object, const RayCaster& rest,
                                       std::vector<Box3> boxes)
    : object_(object), rest_(rest), boxes_(std::move(boxes)) {}

void ObjectShadowCaster::occluded(std::span<const ShadowRay> rays,
                                  std::span<std::uint8_t> blocked) const {
  constexpr std::size_t kBatch = 64;
  std::array<ShadowRay, kBatch> batch;
  std::array<std::size_t, kBatch> where;
  std::array<std::uint8_t, kBatch> hit;
  std::uint64_t cast = 0;
  std::fill(blocked.begin(), blocked.end(), std::uint8_t{1});
  for (std::size_t start = 0; start < rays.size(); start += kBatch) {
    const std::size_t end = std::min(rays.size(), start + kBatch);
    // The object's boxes first (no BVH), then the object itself, then the rest.
    std::size_t n = 0;
    for (std::size_t i = start; i < end; ++i) {
      if (boxes_.segment_meets(rays[i].origin, rays[i].direction, rays[i].t_near, rays[i].t_far)) {
        batch[n] = rays[i];
        where[n++] = i;
      }
    }
    if (n == 0) continue;
    object_.occluded(std::span<const ShadowRay>(batch.data(), n),
                     std::span<std::uint8_t>(hit.data(), n));
    cast += n;
    std::size_t m = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (hit[k]) {
        batch[m] = batch[k];
        where[m++] = where[k];
      }
    if (m == 0) continue;
    rest_.occluded(std::span<const ShadowRay>(batch.data(), m),
                   std::span<std::uint8_t>(hit.data(), m));
    cast += m;
    for (std::size_t k = 0; k < m; ++k) blocked[where[k]] = hit[k];
  }
  if (cast > 0) rays_cast_.fetch_add(cast, std::memory_order_relaxed);
}

void ObjectShadowCaster::intersect(std::span<const ShadowRay>, std::span<RayHit>) const {
  throw std::logic_error("ObjectShadowCaster answers occlusion only");
}

}  // namespace imrad
