// The one split rule of the bintree (solver/geometry/polygon_split): halves across the longest
// edge.
#include "solver/geometry/polygon_split.hpp"

#include <gtest/gtest.h>

namespace imrad {
namespace {

TEST(PolygonSplit, TriangleIsBisectedAcrossItsLongestEdge) {
  const Polygon tri = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(1, 1, 0)};
  const PolygonSplit s = split_across_longest_edge(tri, Vec3::UnitZ());
  ASSERT_EQ(s.first.size(), 3u);
  ASSERT_EQ(s.second.size(), 3u);
  EXPECT_NEAR(polygon_area(s.first) + polygon_area(s.second), polygon_area(tri), 1e-12);
  // Both halves contain the midpoint of the longest edge (2, 0, 0) and the opposite vertex.
  for (const Polygon* half : {&s.first, &s.second}) {
    bool has_mid = false, has_apex = false;
    for (const Vec3& v : *half) {
      has_mid = has_mid || (v - Vec3(2, 0, 0)).norm() < 1e-12;
      has_apex = has_apex || (v - Vec3(1, 1, 0)).norm() < 1e-12;
    }
    EXPECT_TRUE(has_mid && has_apex);
  }
}

TEST(PolygonSplit, RectangleIsHalvedAcrossItsLongSide) {
  const Polygon rect = {Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(3, 1, 0), Vec3(0, 1, 0)};
  const PolygonSplit s = split_across_longest_edge(rect, Vec3::UnitZ());
  EXPECT_NEAR(polygon_area(s.first), 1.5, 1e-12);
  EXPECT_NEAR(polygon_area(s.second), 1.5, 1e-12);
  EXPECT_EQ(s.first.size(), 4u);
  EXPECT_NEAR(polygon_normal(s.first).z(), 1.0, 1e-12);
}

}  // namespace
}  // namespace imrad
