// The renderer's interpolation inside a cell: Wachspress coordinates, as the solver's own
// reconstruction (InteractionMesh::interpolate), so a picture shows the solution exactly.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "solver/mesh/interaction_mesh.hpp"
#include "viz/render/polygon_interpolation.hpp"

namespace imrad {
namespace {

double linear(const Vec3& p) {
  return 3.0 + 2.0 * p.x() - 5.0 * p.y() + 0.5 * p.z();
}

std::vector<double> at_vertices(const Polygon& polygon, double (*field)(const Vec3&)) {
  std::vector<double> values;
  for (const Vec3& v : polygon) values.push_back(field(v));
  return values;
}

TEST(RenderInterpolation, ReproducesLinearFieldsOnConvexPolygons) {
  // A tilted convex pentagon, and points inside, on an edge and just outside it.
  const Vec3 n = Vec3(0.2, -0.3, 1.0).normalized();
  const Vec3 u = n.cross(Vec3::UnitX()).normalized(), w = n.cross(u);
  Polygon pentagon;
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * 3.141592653589793 * k / 5.0 + 0.3;
    pentagon.push_back(Vec3(1, 2, 3) + (1.0 + 0.2 * k) * (std::cos(a) * u + std::sin(a) * w));
  }
  const Vec3 normal = polygon_normal(pentagon);
  const std::vector<double> values = at_vertices(pentagon, linear);
  const Vec3 mid_edge = 0.5 * (pentagon[1] + pentagon[2]);
  const Vec3 outward = (mid_edge - polygon_centroid(pentagon)).normalized();
  for (const Vec3& p :
       std::vector<Vec3>{polygon_centroid(pentagon), 0.3 * pentagon[0] + 0.7 * pentagon[3],
                         mid_edge, mid_edge + 1e-7 * outward, pentagon[4]}) {
    EXPECT_NEAR(interpolate_on_polygon(pentagon, normal, values, p), linear(p), 1e-9);
  }
}

TEST(RenderInterpolation, BilinearOnRectanglesAsTheSolver) {
  const Polygon rect = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(0, 1, 0)};
  const std::vector<double> values = {1.0, 4.0, 10.0, 2.0};  // not linear
  for (const Vec3& p : std::vector<Vec3>{Vec3(0.5, 0.5, 0), Vec3(1.7, 0.1, 0), Vec3(1.0, 1.0, 0),
                                         Vec3(0.01, 0.9, 0)}) {
    std::array<double, 4> weights{};
    wachspress_weights(rect, Vec3::UnitZ(), p, weights);
    double expected = 0.0;
    for (std::size_t k = 0; k < 4; ++k) expected += weights[k] * values[k];
    const double s = p.x() / 2.0, t = p.y();
    const double bilinear =
        (1 - s) * (1 - t) * 1.0 + s * (1 - t) * 4.0 + s * t * 10.0 + (1 - s) * t * 2.0;
    EXPECT_NEAR(interpolate_on_polygon(rect, Vec3::UnitZ(), values, p), expected, 1e-12);
    EXPECT_NEAR(expected, bilinear, 1e-12);
  }
}

TEST(RenderInterpolation, StraightVerticesAndTinyCellsDoNotBreakIt) {
  // A vertex in the middle of an edge (no turn) and a cell of 1 µm.
  const Polygon five = {Vec3(0, 0, 0), Vec3(1e-6, 0, 0), Vec3(2e-6, 0, 0), Vec3(2e-6, 1e-6, 0),
                        Vec3(0, 1e-6, 0)};
  const std::vector<double> values = at_vertices(five, linear);
  for (const Vec3& p :
       std::vector<Vec3>{Vec3(0.5e-6, 0.0, 0), Vec3(1.5e-6, 0.5e-6, 0), Vec3(1e-6, 1e-6, 0)}) {
    EXPECT_NEAR(interpolate_on_polygon(five, Vec3::UnitZ(), values, p), linear(p), 1e-9);
  }
}

}  // namespace
}  // namespace imrad
