// The visibility of the light an object changes: clear exactly where the object cuts a segment
// and nothing else does; rays that miss the object's boxes are answered without a BVH.
#include "solver/raycast/object_shadow_caster.hpp"

#include <gtest/gtest.h>

#include <array>

namespace imrad {
namespace {

// A unit square in the plane z = height, centred on (cx, cy).
Polygon square(double cx, double cy, double height) {
  return {Vec3(cx - 0.5, cy - 0.5, height), Vec3(cx + 0.5, cy - 0.5, height),
          Vec3(cx + 0.5, cy + 0.5, height), Vec3(cx - 0.5, cy + 0.5, height)};
}

Box3 box_of(const Polygon& p) {
  Box3 b;
  for (const Vec3& v : p) b.extend(v);
  b.min().array() -= 1e-3;
  b.max().array() += 1e-3;
  return b;
}

// A vertical segment from z = 0 to z = 3 at (x, y).
ShadowRay upward(double x, double y) {
  return ShadowRay{Vec3(x, y, 0.0), Vec3(0.0, 0.0, 1.0), 1e-6, 3.0};
}

TEST(ObjectShadowCaster, ClearWhereTheObjectAloneCutsTheSegment) {
  const Polygon object = square(0.0, 0.0, 1.0);
  // The rest: a square above the object's right half and one off to the side.
  const auto object_rays = make_embree_ray_caster({object});
  const auto rest_rays = make_embree_ray_caster({square(0.5, 0.0, 2.0), square(5.0, 0.0, 1.0)});
  const ObjectShadowCaster through(*object_rays, *rest_rays, {box_of(object)});
  const std::array<ShadowRay, 5> rays = {
      upward(-0.25, 0.0),  // the object alone: clear
      upward(0.25, 0.0),   // the object and the rest above it: blocked
      upward(5.0, 0.0),    // the rest alone: blocked
      upward(9.0, 0.0),    // nothing: blocked (no light the object changes)
      ShadowRay{Vec3(-0.25, 0.0, 0.0), Vec3(0.0, 0.0, 1.0), 1e-6,
                0.9995},  // in the box, short of it
  };
  std::array<std::uint8_t, 5> blocked{};
  through.occluded(rays, blocked);
  EXPECT_EQ(blocked[0], 0);
  EXPECT_EQ(blocked[1], 1);
  EXPECT_EQ(blocked[2], 1);
  EXPECT_EQ(blocked[3], 1);
  EXPECT_EQ(blocked[4], 1);
  // Rays 2 and 3 miss the object's box: never cast. Ray 4 meets the box but not the object.
  // Rays 0 and 1 hit the object and are cast against the rest too: 3 + 2.
  EXPECT_EQ(through.rays_cast(), 5u);
}

TEST(ObjectShadowCaster, ClosestHitsAreRefused) {
  const auto object_rays = make_embree_ray_caster({square(0.0, 0.0, 1.0)});
  const ObjectShadowCaster through(*object_rays, *object_rays, {});
  EXPECT_THROW(through.intersect(upward(0.0, 0.0)), std::logic_error);
}

}  // namespace
}  // namespace imrad
