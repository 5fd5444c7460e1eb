// Which faces lie over each other in one plane, and over how much: against the areas of
// rectangles' intersections, which are exact.
#include "solver/geometry/coplanar_overlap.hpp"

#include <gtest/gtest.h>

#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

using testing::rect_z;

PlanarFace face(int id, const Polygon& p) {
  return {id, polygon_normal(p), {p}, polygon_area(p)};
}

TEST(CoplanarOverlap, IntersectionOfConvexPolygonsHasTheExactArea) {
  const Polygon a = rect_z(0, 0, 2, 1, 0, true);
  EXPECT_NEAR(convex_overlap_area(a, rect_z(1, 0.5, 3, 2, 0, true), Vec3::UnitZ()), 0.5, 1e-12);
  EXPECT_NEAR(convex_overlap_area(a, a, Vec3::UnitZ()), 2.0, 1e-12);
  EXPECT_EQ(convex_overlap_area(a, rect_z(2, 0, 3, 1, 0, true), Vec3::UnitZ()), 0.0);  // edge
  const Polygon triangle = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)};
  EXPECT_NEAR(convex_overlap_area(triangle, rect_z(0, 0, 1, 1, 0, true), Vec3::UnitZ()), 1.0,
              1e-12);
}

TEST(CoplanarOverlap, TheSmallerOrTheLaterFaceCovers) {
  const std::vector<PlanarFace> faces = {face(0, rect_z(0, 0, 4, 3, 0, true)),
                                         face(1, rect_z(1, 1, 2, 2, 0, true)),   // a rug
                                         face(2, rect_z(5, 0, 6, 1, 0, true)),   // apart
                                         face(3, rect_z(5, 0, 6, 1, 0, true))};  // doubled
  const std::vector<CoveredFace> found = find_covered_faces(faces, 1e-6);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].covered, 0);
  EXPECT_EQ(found[0].covering, 1);
  EXPECT_NEAR(found[0].overlap_m2, 1.0, 1e-12);
  EXPECT_EQ(found[1].covered, 2);
  EXPECT_EQ(found[1].covering, 3);
}

TEST(CoplanarOverlap, OtherPlanesFacingsAndEdgeContactsAreNotCovering) {
  const std::vector<PlanarFace> faces = {
      face(0, rect_z(0, 0, 4, 3, 0, true)),
      face(1, rect_z(1, 1, 2, 2, 1e-4, true)),       // above the tolerance: a thin object
      face(2, rect_z(1, 1, 2, 2, 0, false)),         // back to back
      face(3, rect_z(4, 0, 5, 3, 0, true)),          // meets along an edge
      face(4, rect_z(0.5, 0.5, 1, 1, 5e-7, true))};  // within it: covers
  const std::vector<CoveredFace> found = find_covered_faces(faces, 1e-6);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].covered, 0);
  EXPECT_EQ(found[0].covering, 4);
  EXPECT_NEAR(found[0].overlap_m2, 0.25, 1e-9);
}

TEST(CoplanarOverlap, InsideConvexKeepsToThePlaneAndTheEdges) {
  const Polygon p = rect_z(0, 0, 1, 1, 0, true);
  EXPECT_TRUE(inside_convex(p, Vec3::UnitZ(), Vec3(0.5, 0.5, 1e-7), 1e-6));
  EXPECT_FALSE(inside_convex(p, Vec3::UnitZ(), Vec3(0.5, 0.5, 1e-5), 1e-6));
  EXPECT_FALSE(inside_convex(p, Vec3::UnitZ(), Vec3(1.01, 0.5, 0), 1e-6));
}

}  // namespace
}  // namespace imrad
