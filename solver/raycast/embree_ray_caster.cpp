// Embree 3 implementation of RayCaster: one static triangle mesh of every blocker, occlusion
// queries through the stream API (rtcOccluded1M), which Embree packetises internally; closest
// hits through rtcIntersect1M, mapped back from triangles to the caller's polygons.
#include <embree3/rtcore.h>

#include <atomic>
#include <limits>
#include <stdexcept>
#include <string>

#include "solver/raycast/ray_caster.hpp"

namespace imrad {
namespace {

class EmbreeRayCaster final : public RayCaster {
 public:
  explicit EmbreeRayCaster(const std::vector<Polygon>& blockers) {
    // Default settings: with "threads=N" Embree's TBB scheduler installs a process-wide
    // tbb::global_control(max_allowed_parallelism, N), which made every parallel_for of the
    // solver run on one thread (seen: one thread in the process, user time = wall time).
    device_ = rtcNewDevice(nullptr);
    if (device_ == nullptr) throw std::runtime_error("Embree: cannot create a device");
    scene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);

    std::size_t vertex_count = 0, triangle_count = 0;
    for (const Polygon& p : blockers) {
      vertex_count += p.size();
      triangle_count += p.size() >= 3 ? p.size() - 2 : 0;
    }
    if (triangle_count > 0) {
      RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
          geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertex_count));
      auto* triangles = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                  3 * sizeof(unsigned), triangle_count));
      std::size_t v = 0, t = 0;
      triangle_polygon_.reserve(triangle_count);
      for (std::size_t pi = 0; pi < blockers.size(); ++pi) {
        const Polygon& p = blockers[pi];
        const auto base = static_cast<unsigned>(v);
        for (const Vec3& q : p) {
          vertices[3 * v + 0] = static_cast<float>(q.x());
          vertices[3 * v + 1] = static_cast<float>(q.y());
          vertices[3 * v + 2] = static_cast<float>(q.z());
          ++v;
        }
        for (std::size_t i = 1; i + 1 < p.size(); ++i) {  // fan: pieces are convex
          triangles[3 * t + 0] = base;
          triangles[3 * t + 1] = base + static_cast<unsigned>(i);
          triangles[3 * t + 2] = base + static_cast<unsigned>(i + 1);
          triangle_polygon_.push_back(static_cast<int>(pi));
          ++t;
        }
      }
      rtcCommitGeometry(geometry);
      rtcAttachGeometry(scene_, geometry);
      rtcReleaseGeometry(geometry);
      memory_bytes_ = vertex_count * 3 * sizeof(float) + triangle_count * 3 * sizeof(unsigned);
      // Embree's BVH is roughly 2–3 nodes' worth per triangle; count what we can know.
      memory_bytes_ += triangle_count * (64 + sizeof(int));
    }
    rtcCommitScene(scene_);
    const RTCError error = rtcGetDeviceError(device_);
    if (error != RTC_ERROR_NONE)
      throw std::runtime_error("Embree: scene build failed (error " + std::to_string(error) + ")");
  }

  ~EmbreeRayCaster() override {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  EmbreeRayCaster(const EmbreeRayCaster&) = delete;
  EmbreeRayCaster& operator=(const EmbreeRayCaster&) = delete;

  void occluded(std::span<const ShadowRay> rays, std::span<std::uint8_t> blocked) const override {
    constexpr std::size_t kBatch = 64;
    RTCRay batch[kBatch];
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    for (std::size_t start = 0; start < rays.size(); start += kBatch) {
      const std::size_t count = std::min(kBatch, rays.size() - start);
      for (std::size_t i = 0; i < count; ++i) {
        const ShadowRay& r = rays[start + i];
        RTCRay& e = batch[i];
        e.org_x = static_cast<float>(r.origin.x());
        e.org_y = static_cast<float>(r.origin.y());
        e.org_z = static_cast<float>(r.origin.z());
        e.dir_x = static_cast<float>(r.direction.x());
        e.dir_y = static_cast<float>(r.direction.y());
        e.dir_z = static_cast<float>(r.direction.z());
        e.tnear = static_cast<float>(r.t_near);
        e.tfar = static_cast<float>(r.t_far);
        e.time = 0.0f;
        e.mask = std::numeric_limits<unsigned>::max();
        e.id = static_cast<unsigned>(i);
        e.flags = 0;
      }
      rtcOccluded1M(scene_, &context, batch, static_cast<unsigned>(count), sizeof(RTCRay));
      // A blocked ray has tfar set to -inf by Embree.
      for (std::size_t i = 0; i < count; ++i) blocked[start + i] = batch[i].tfar < 0.0f ? 1 : 0;
    }
    rays_cast_.fetch_add(rays.size(), std::memory_order_relaxed);
  }

  void intersect(std::span<const ShadowRay> rays, std::span<RayHit> hits) const override {
    constexpr std::size_t kBatch = 64;
    RTCRayHit batch[kBatch];
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    for (std::size_t start = 0; start < rays.size(); start += kBatch) {
      const std::size_t count = std::min(kBatch, rays.size() - start);
      for (std::size_t i = 0; i < count; ++i) {
        const ShadowRay& r = rays[start + i];
        RTCRayHit& e = batch[i];
        e.ray.org_x = static_cast<float>(r.origin.x());
        e.ray.org_y = static_cast<float>(r.origin.y());
        e.ray.org_z = static_cast<float>(r.origin.z());
        e.ray.dir_x = static_cast<float>(r.direction.x());
        e.ray.dir_y = static_cast<float>(r.direction.y());
        e.ray.dir_z = static_cast<float>(r.direction.z());
        e.ray.tnear = static_cast<float>(r.t_near);
        e.ray.tfar = static_cast<float>(r.t_far);
        e.ray.time = 0.0f;
        e.ray.mask = std::numeric_limits<unsigned>::max();
        e.ray.id = static_cast<unsigned>(i);
        e.ray.flags = 0;
        e.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        e.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect1M(scene_, &context, batch, static_cast<unsigned>(count), sizeof(RTCRayHit));
      for (std::size_t i = 0; i < count; ++i) {
        RayHit& h = hits[start + i];
        const RTCRayHit& e = batch[i];
        if (e.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
          h = RayHit{};
          continue;
        }
        h.polygon = triangle_polygon_[e.hit.primID];
        h.t = static_cast<double>(e.ray.tfar);
        // Embree's Ng = (v1 - v0) × (v2 - v0): the fan's winding, as polygon_normal (tested).
        const Vec3 ng(static_cast<double>(e.hit.Ng_x), static_cast<double>(e.hit.Ng_y),
                      static_cast<double>(e.hit.Ng_z));
        const double n = ng.norm();
        h.geometric_normal = n > 0.0 ? Vec3(ng / n) : Vec3::Zero();
      }
    }
    rays_cast_.fetch_add(rays.size(), std::memory_order_relaxed);
  }

  std::uint64_t rays_cast() const override { return rays_cast_.load(std::memory_order_relaxed); }
  std::uint64_t memory_bytes() const override { return memory_bytes_; }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::uint64_t memory_bytes_ = 0;
  std::vector<int> triangle_polygon_;  // Embree primID → index into the blockers
  mutable std::atomic<std::uint64_t> rays_cast_{0};
};

}  // namespace

std::unique_ptr<RayCaster> make_embree_ray_caster(const std::vector<Polygon>& blockers) {
  return std::make_unique<EmbreeRayCaster>(blockers);
}

}  // namespace imrad
