#include "solver/mesh/interaction_mesh.hpp"

#include <gtest/gtest.h>

#include "solver/geometry/polygon_split.hpp"

namespace imrad {
namespace {

double linear(const Vec3& p) {
  return 3.0 + 2.0 * p.x() - 5.0 * p.y();
}

TEST(Wachspress, ReproducesLinearFieldsOnConvexPolygons) {
  const std::vector<Polygon> polygons = {
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)},
      {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2.5, 1, 0), Vec3(0, 1.2, 0)},
      {Vec3(0, 0, 0), Vec3(1, -0.3, 0), Vec3(1.8, 0.5, 0), Vec3(1, 1.4, 0), Vec3(-0.2, 0.9, 0)}};
  for (const Polygon& polygon : polygons) {
    const Vec3 c = polygon_centroid(polygon);
    for (const Vec3& q : {c, Vec3(0.5 * (c + polygon[0])), Vec3(0.5 * (polygon[0] + polygon[1]))}) {
      std::vector<double> w(polygon.size());
      wachspress_weights(polygon, Vec3::UnitZ(), q, w);
      double value = 0.0, total = 0.0;
      for (std::size_t i = 0; i < polygon.size(); ++i) {
        value += w[i] * linear(polygon[i]);
        total += w[i];
      }
      // Linear precision holds to rounding.
      EXPECT_NEAR(total, 1.0, 1e-12);
      EXPECT_NEAR(value, linear(q), 1e-12);
    }
  }
}

TEST(InteractionMesh, IntegratesPiecewiseLinearExactly) {
  // One quad root split once; a linear field integrates to its value at the centroid × area.
  const Polygon quad = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(0, 1, 0)};
  InteractionMesh mesh(1, Vec3::UnitZ());
  std::vector<std::int32_t> ids;
  for (const Vec3& v : quad) {
    const double e = linear(v);
    ids.push_back(mesh.add_vertex(v, std::span<const double>(&e, 1)));
  }
  mesh.add_node(ids, 0, 0);
  mesh.set_root_count(1);
  const PolygonSplit halves = split_across_longest_edge(quad, Vec3::UnitZ());
  for (const Polygon* half : {&halves.first, &halves.second}) {
    std::vector<std::int32_t> child;
    for (const Vec3& v : *half) {
      const double e = linear(v);
      child.push_back(mesh.add_vertex(v, std::span<const double>(&e, 1)));
    }
    const std::int32_t node = mesh.add_node(child, 1, 0);
    if (half == &halves.first) mesh.set_children(0, node);
  }
  double flux = 0.0;
  mesh.integrate(std::span<double>(&flux, 1));
  // Values are stored as float: 1e-6 relative.
  EXPECT_NEAR(flux, 2.0 * linear(Vec3(1, 0.5, 0)), 1e-5);
  EXPECT_EQ(mesh.leaf_count(), 2u);
  EXPECT_EQ(mesh.find_leaf(0, Vec3(0.2, 0.5, 0)) != mesh.find_leaf(0, Vec3(1.8, 0.5, 0)), true);
}

}  // namespace
}  // namespace imrad
