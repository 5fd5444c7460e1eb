// The vertex averaging of HR's display (solver/hr/hr_vertex_values): weights are the angles
// the touching leaves cover around a vertex, so a linear field sampled at the centres of a
// regular grid comes back exactly at interior vertices, and a T-vertex on a big leaf's edge
// takes half its value from that leaf.
#include <gtest/gtest.h>

#include <numeric>

#include "solver/hr/hr_vertex_values.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

double row_value(const VertexStencils& s, std::size_t row, const std::vector<double>& cells) {
  double v = 0.0;
  for (std::size_t k = s.offsets[row]; k < s.offsets[row + 1]; ++k)
    v += s.weight[k] * cells[static_cast<std::size_t>(s.leaf[k])];
  return v;
}

TEST(HrVertexValues, LinearFieldOnRegularGridIsExactAtInteriorVertices) {
  std::vector<Polygon> squares;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) squares.push_back(testing::rect_z(i, j, i + 1, j + 1, 2.0, true));
  std::vector<const Polygon*> leaves;
  std::vector<double> cells;
  const auto field = [](const Vec3& p) { return 3.0 + 2.0 * p.x() - 5.0 * p.y(); };
  for (const Polygon& p : squares) {
    leaves.push_back(&p);
    cells.push_back(field(polygon_centroid(p)));
  }
  const VertexStencils s = vertex_stencils(leaves, Vec3::UnitZ(), 1e-9);
  ASSERT_EQ(s.offsets.size(), 4 * 16 + 1u);
  std::size_t row = 0, interior = 0;
  for (const Polygon& p : squares)
    for (const Vec3& v : p) {
      const double sum =
          std::accumulate(s.weight.begin() + static_cast<std::ptrdiff_t>(s.offsets[row]),
                          s.weight.begin() + static_cast<std::ptrdiff_t>(s.offsets[row + 1]), 0.0);
      EXPECT_NEAR(sum, 1.0, 1e-12);
      const bool inside = v.x() > 0.5 && v.x() < 3.5 && v.y() > 0.5 && v.y() < 3.5;
      if (inside) {
        ++interior;
        EXPECT_EQ(s.offsets[row + 1] - s.offsets[row], 4u);  // four squares meet there
        EXPECT_NEAR(row_value(s, row, cells), field(v), 1e-12);
      }
      ++row;
    }
  EXPECT_EQ(interior, 9u * 4u);  // 9 interior vertices, each a corner of 4 squares
}

TEST(HrVertexValues, TVertexTakesHalfFromTheBigLeaf) {
  const Polygon big = testing::rect_z(0, 0, 2, 2, 0.0, true);
  const Polygon lower = testing::rect_z(2, 0, 3, 1, 0.0, true);
  const Polygon upper = testing::rect_z(2, 1, 3, 2, 0.0, true);
  const VertexStencils s = vertex_stencils({&big, &lower, &upper}, Vec3::UnitZ(), 1e-9);
  // lower's vertices: (2,0), (3,0), (3,1), (2,1); the T-vertex (2,1) is row 4 + 3.
  const std::size_t row = 4 + 3;
  const std::vector<double> cells = {10.0, 20.0, 40.0};
  // π from the big square, π/2 from each small one.
  EXPECT_NEAR(row_value(s, row, cells), 0.5 * 10.0 + 0.25 * 20.0 + 0.25 * 40.0, 1e-12);
  // A boundary corner of one leaf alone keeps its value.
  EXPECT_NEAR(row_value(s, 0, cells), 10.0, 1e-12);
}

}  // namespace
}  // namespace imrad
