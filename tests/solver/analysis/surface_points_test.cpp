// Points on surfaces and values read off result blocks: what imrad bench compares against the
// reference. A linear field must come back exactly (the lookup is the blocks' own linear
// interpolation), and the lattice must cover every surface from inside.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/analysis/surface_points.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

TEST(SurfacePoints, LatticeCoversEverySurfaceFromInside) {
  Scene scene = testing::grey_scene();
  scene.materials.push_back(Material{"paint", {0.5}, 0.0, false, 1.0});
  testing::add_inward_box(scene, 3.0, 2.0, 2.5, false);
  const PreparedScene state(scene, scene.solver);
  const std::vector<SurfacePoint> points = surface_points(state, 200);
  // About the count asked: the lattice spacing is √(A / N), rounded per face.
  EXPECT_GT(points.size(), 150u);
  EXPECT_LT(points.size(), 260u);
  std::vector<int> per_surface(6, 0);
  for (const SurfacePoint& p : points) {
    ASSERT_GE(p.surface_id, 0);
    ++per_surface[static_cast<std::size_t>(p.surface_id)];
    const ReceiverSurface& r = state.receivers()[static_cast<std::size_t>(p.surface_id)];
    EXPECT_NEAR((p.probe.position - r.pieces[0][0]).dot(r.normal), 0.0, 1e-12);  // on its plane
    EXPECT_EQ(p.probe.normal, r.normal);
    const Vec3& x = p.probe.position;
    EXPECT_TRUE(x.x() > 0.0 - 1e-12 && x.x() < 3.0 + 1e-12 && x.y() > -1e-12 &&
                x.y() < 2.0 + 1e-12);
  }
  for (int count : per_surface) EXPECT_GT(count, 0);
}

TEST(ResultValuesAt, LinearFieldIsExactAndCellArraysAreConstant) {
  // Two blocks: a quad on surface 0 with E = 2x + 3y + 1 at its vertices, a triangle on surface 1.
  MultiBlockResult result;
  PolygonMeshBlock quad;
  quad.points = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(0, 1, 0)};
  quad.cell_offsets = {0, 4};
  quad.connectivity = {0, 1, 2, 3};
  NamedArray e{"E_total", {}, false};
  for (const Vec3& p : quad.points) e.values.push_back(2 * p.x() + 3 * p.y() + 1);
  quad.point_arrays = {e};
  quad.cell_arrays = {NamedArray{"surface_id", {0}, true}, NamedArray{"depth", {4}, true}};
  result.blocks.push_back(quad);
  PolygonMeshBlock tri;
  tri.points = {Vec3(0, 0, 1), Vec3(0, 1, 1), Vec3(1, 0, 1)};  // faces -z
  tri.cell_offsets = {0, 3};
  tri.connectivity = {0, 1, 2};
  tri.point_arrays = {NamedArray{"E_total", {5, 5, 5}, false}};
  tri.cell_arrays = {NamedArray{"surface_id", {1}, true}, NamedArray{"depth", {7}, true}};
  result.blocks.push_back(tri);

  const std::vector<SurfacePoint> points = {
      {ProbePoint{Vec3(0.3, 0.7, 0), Vec3(0, 0, 1)}, 0},
      {ProbePoint{Vec3(1.9, 0.1, 0), Vec3(0, 0, 1)}, 0},
      {ProbePoint{Vec3(0.2, 0.2, 1), Vec3(0, 0, -1)}, 1},
      {ProbePoint{Vec3(0.9, 0.9, 1), Vec3(0, 0, -1)}, 1},  // outside the triangle
      {ProbePoint{Vec3(0.5, 0.5, 0), Vec3(0, 0, 1)}, 5}};  // no such surface
  const std::vector<double> e_total = result_values_at(result, points, "E_total");
  EXPECT_NEAR(e_total[0], 2 * 0.3 + 3 * 0.7 + 1, 1e-12);
  EXPECT_NEAR(e_total[1], 2 * 1.9 + 3 * 0.1 + 1, 1e-12);
  EXPECT_NEAR(e_total[2], 5.0, 1e-12);
  EXPECT_TRUE(std::isnan(e_total[3]));
  EXPECT_TRUE(std::isnan(e_total[4]));
  const std::vector<double> depth = result_values_at(result, points, "depth");
  EXPECT_EQ(depth[0], 4.0);
  EXPECT_EQ(depth[2], 7.0);
}

}  // namespace
}  // namespace imrad
