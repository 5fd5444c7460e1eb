// Closest-hit and occlusion queries of the Embree ray caster on polygons whose answer is known.
#include <gtest/gtest.h>

#include "solver/raycast/ray_caster.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

using testing::rect_z;

TEST(EmbreeRayCaster, ClosestHitNamesThePolygonItsDistanceAndWindingNormal) {
  // Two stacked squares: the lower one (index 1) faces up, the upper one (index 0) faces down.
  const std::vector<Polygon> blockers = {rect_z(0, 0, 1, 1, 2.0, false),
                                         rect_z(0, 0, 1, 1, 1.0, true)};
  const auto caster = make_embree_ray_caster(blockers);
  const ShadowRay up{Vec3(0.3, 0.6, 0.0), Vec3(0, 0, 1), 0.0, 10.0};
  const RayHit first = caster->intersect(up);
  ASSERT_TRUE(first.hit());
  EXPECT_EQ(first.polygon, 1);
  // Embree works in float: 1e-6 relative is its resolution at t ≈ 1.
  EXPECT_NEAR(first.t, 1.0, 1e-6);
  EXPECT_NEAR((first.geometric_normal - polygon_normal(blockers[1])).norm(), 0.0, 1e-6);

  const ShadowRay from_between{Vec3(0.3, 0.6, 1.5), Vec3(0, 0, 2), 0.0, 10.0};
  const RayHit second = caster->intersect(from_between);
  ASSERT_TRUE(second.hit());
  EXPECT_EQ(second.polygon, 0);
  EXPECT_NEAR(second.t, 0.25, 1e-6);  // t in units of the direction's length (2)
  EXPECT_NEAR((second.geometric_normal - polygon_normal(blockers[0])).norm(), 0.0, 1e-6);

  const ShadowRay miss{Vec3(1.5, 0.5, 0.0), Vec3(0, 0, 1), 0.0, 10.0};
  EXPECT_FALSE(caster->intersect(miss).hit());
  const ShadowRay short_ray{Vec3(0.3, 0.6, 0.0), Vec3(0, 0, 1), 0.0, 0.9};
  EXPECT_FALSE(caster->intersect(short_ray).hit());
  EXPECT_FALSE(caster->occluded(short_ray));
  EXPECT_TRUE(caster->occluded(up));
}

TEST(EmbreeRayCaster, FanTrianglesOfAPentagonMapBackToOnePolygon) {
  const Polygon pentagon = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2.5, 1, 0), Vec3(1, 2, 0),
                            Vec3(-0.5, 1, 0)};
  const auto caster = make_embree_ray_caster({rect_z(5, 5, 6, 6, 0, true), pentagon});
  std::vector<ShadowRay> rays;
  for (double x : {0.2, 1.0, 2.0, 1.0, -0.2})
    for (double y : {0.2, 1.0, 1.8}) rays.push_back({Vec3(x, y, 1.0), Vec3(0, 0, -1), 0.0, 5.0});
  std::vector<RayHit> hits(rays.size());
  caster->intersect(rays, hits);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    // Inside a counter-clockwise convex polygon: left of every edge.
    bool inside = true;
    for (std::size_t k = 0; k < pentagon.size(); ++k) {
      const Vec3 edge = pentagon[(k + 1) % pentagon.size()] - pentagon[k];
      const Vec3 to_point = rays[i].origin - pentagon[k];
      if (edge.x() * to_point.y() - edge.y() * to_point.x() <= 0.0) inside = false;
    }
    EXPECT_EQ(hits[i].hit(), inside) << i;
    if (inside) {
      EXPECT_EQ(hits[i].polygon, 1) << i;
    }
  }
}

}  // namespace
}  // namespace imrad
