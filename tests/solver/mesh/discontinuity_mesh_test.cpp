// Discontinuity meshing in the mesh builder, and the overlay of trees it makes differ.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/geometry/polygon_split.hpp"
#include "solver/mesh/discontinuity_split.hpp"
#include "solver/mesh/mesh_builder.hpp"
#include "solver/mesh/mesh_sum.hpp"
#include "solver/mesh/union_mesh.hpp"
#include "tests/solver/mesh/function_source.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

using testing::FunctionSource;

const std::vector<Polygon> kFloor = {testing::rect_z(0, 0, 2, 1, 0, true)};
constexpr double kEdgeX = 0.77;

// A line across the floor at x = kEdgeX.
DiscontinuityLines edge_line(bool jump) {
  return {DiscontinuityLine{Vec3(kEdgeX, -0.5, 0), Vec3(kEdgeX, 1.5, 0), jump}};
}

double flux(const InteractionMesh& mesh) {
  std::vector<double> out(1);
  mesh.integrate(out);
  return out[0];
}

TEST(DiscontinuityMesh, AShadowEdgeOnALineIsOneSplitAndExact) {
  // 500 lux lit, 50 in the shadow: the step lies on the line.
  FunctionSource step([](const Vec3& p) { return p.x() > kEdgeX ? 500.0 : 50.0; });
  RefinementSettings settings;
  MeshBuildCounters counters;
  const DiscontinuityLines lines = edge_line(true);
  const InteractionMesh with =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), step, settings, counters, &lines);
  const double exact = 50.0 * kEdgeX + 500.0 * (2.0 - kEdgeX);
  // Two patches, each constant, with corners of their own on the line: exact to float.
  EXPECT_EQ(with.leaf_count(), 2u);
  EXPECT_NEAR(flux(with), exact, 1e-6 * exact);
  const InteractionMesh without =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), step, settings, counters);
  EXPECT_GT(without.leaf_count(), 10u);
  EXPECT_GT(std::abs(flux(without) - exact), 1e-3 * exact);  // the bintree's stair-step
}

TEST(DiscontinuityMesh, ASlopeChangeOnALineIsOneSplitAndExact) {
  // The sun's penumbra limit: continuous, with a kink on the line.
  FunctionSource kink([](const Vec3& p) { return 100.0 + 300.0 * std::max(0.0, p.x() - kEdgeX); });
  RefinementSettings settings;
  MeshBuildCounters counters;
  const DiscontinuityLines lines = edge_line(false);
  const InteractionMesh mesh =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), kink, settings, counters, &lines);
  const double rest = 2.0 - kEdgeX;
  const double exact = 100.0 * 2.0 + 300.0 * 0.5 * rest * rest;
  EXPECT_EQ(mesh.leaf_count(), 2u);
  EXPECT_NEAR(flux(mesh), exact, 1e-6 * exact);
}

TEST(DiscontinuityMesh, ALineWhereTheLightIsSmoothIsNotUsed) {
  // The edge casting the line is hidden here: the probes agree, the patch stays whole.
  FunctionSource linear([](const Vec3& p) { return 100.0 + 40.0 * p.x(); });
  RefinementSettings settings;
  MeshBuildCounters counters;
  const DiscontinuityLines lines = edge_line(true);
  const InteractionMesh mesh =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), linear, settings, counters, &lines);
  EXPECT_EQ(mesh.leaf_count(), 1u);
}

TEST(DiscontinuityMesh, AShortShadowLineSplitsOnlyWhereTheStepIs) {
  // A step along x = kEdgeX for y < 0.5 only (a shadow's corner inside the patch).
  FunctionSource corner([](const Vec3& p) { return p.x() > kEdgeX || p.y() > 0.5 ? 500.0 : 50.0; });
  RefinementSettings settings;
  MeshBuildCounters counters;
  const DiscontinuityLines lines = {
      DiscontinuityLine{Vec3(kEdgeX, -0.5, 0), Vec3(kEdgeX, 0.5, 0), true},
      DiscontinuityLine{Vec3(-0.5, 0.5, 0), Vec3(kEdgeX, 0.5, 0), true}};
  const InteractionMesh mesh =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), corner, settings, counters, &lines);
  const double exact = 500.0 * 2.0 - 450.0 * kEdgeX * 0.5;
  EXPECT_LE(mesh.leaf_count(), 4u);
  EXPECT_NEAR(flux(mesh), exact, 1e-6 * exact);
}

TEST(DiscontinuityMesh, TheUnionOfTreesSplitApartCarriesEachMeshExactly) {
  FunctionSource step([](const Vec3& p) { return p.x() > kEdgeX ? 500.0 : 50.0; });
  FunctionSource other([](const Vec3& p) { return p.y() > 0.31 ? 80.0 : 10.0; });
  RefinementSettings settings;
  MeshBuildCounters counters;
  const DiscontinuityLines along_x = edge_line(true);
  const DiscontinuityLines along_y = {DiscontinuityLine{Vec3(-1, 0.31, 0), Vec3(3, 0.31, 0), true}};
  const InteractionMesh a =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), step, settings, counters, &along_x);
  const InteractionMesh b =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), other, settings, counters, &along_y);
  // The overlay cuts the floor in four; each leaf's corners carry each mesh's own value.
  std::size_t leaves = 0;
  double flux_a = 0.0, flux_b = 0.0;
  for_each_union_leaf(kFloor, Vec3::UnitZ(), {&a, &b}, 1, [&](const UnionLeaf& leaf) {
    ++leaves;
    const Vec3 centre = polygon_centroid(leaf.polygon);
    const std::size_t n = leaf.polygon.size();
    for (std::size_t v = 0; v < n; ++v) {
      EXPECT_NEAR(leaf.values[v], centre.x() > kEdgeX ? 500.0 : 50.0, 1e-3);
      EXPECT_NEAR(leaf.values[n + v], centre.y() > 0.31 ? 80.0 : 10.0, 1e-3);
      flux_a += polygon_area(leaf.polygon) * leaf.values[v] / static_cast<double>(n);
      flux_b += polygon_area(leaf.polygon) * leaf.values[n + v] / static_cast<double>(n);
    }
  });
  EXPECT_EQ(leaves, 4u);
  EXPECT_NEAR(flux_a, flux(a), 1e-6 * flux(a));
  EXPECT_NEAR(flux_b, flux(b), 1e-6 * flux(b));
  // Their sum is one mesh on that overlay.
  const InteractionMesh sum = sum_meshes(a, b);
  EXPECT_EQ(sum.leaf_count(), 4u);
  EXPECT_NEAR(flux(sum), flux(a) + flux(b), 1e-6 * (flux(a) + flux(b)));
}

TEST(DiscontinuityMesh, ARebuildKeepsNothingWhereTheLinesMoved) {
  // The old mesh was split at x = 0.5; the step has moved to kEdgeX. A predicate accepting
  // every patch right of x = 0.5 must not keep the old right half [0.5, 2] for the new one,
  // [kEdgeX, 2]: a node is kept only where the new splits make the very same polygon.
  FunctionSource old_step([](const Vec3& p) { return p.x() > 0.5 ? 500.0 : 50.0; });
  FunctionSource new_step([](const Vec3& p) { return p.x() > kEdgeX ? 500.0 : 50.0; });
  RefinementSettings settings;
  MeshBuildCounters counters;
  const DiscontinuityLines old_lines = {
      DiscontinuityLine{Vec3(0.5, -0.5, 0), Vec3(0.5, 1.5, 0), true}};
  const DiscontinuityLines new_lines = edge_line(true);
  const InteractionMesh old =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), old_step, settings, counters, &old_lines);
  const InteractionMesh rebuilt = rebuild_interaction_mesh(
      old, kFloor, Vec3::UnitZ(), new_step, settings, counters,
      [](const Polygon& p) {
        for (const Vec3& v : p)
          if (v.x() < 0.5 - 1e-9) return false;
        return true;
      },
      &new_lines);
  const double exact = 50.0 * kEdgeX + 500.0 * (2.0 - kEdgeX);
  EXPECT_NEAR(flux(rebuilt), exact, 1e-6 * exact);
}

TEST(DiscontinuityMesh, ChordsAreTheSegmentsInsideThePatch) {
  const DiscontinuityLines lines = {
      DiscontinuityLine{Vec3(0.5, -1, 0), Vec3(0.5, 0.5, 0), true},    // ends inside
      DiscontinuityLine{Vec3(3, 0, 0), Vec3(4, 1, 0), true},           // outside
      DiscontinuityLine{Vec3(1e-6, -1, 0), Vec3(1e-6, 2, 0), false}};  // too near a side
  const std::vector<std::uint32_t> all = {0, 1, 2};
  const auto chords = crossing_chords(kFloor[0], Vec3::UnitZ(), lines, all, 1e-4);
  ASSERT_EQ(chords.size(), 1u);
  EXPECT_EQ(chords[0].line, 0u);
  EXPECT_NEAR(chords[0].length_m, 0.5, 1e-12);
  const auto probes = chord_probes(chords[0], kFloor[0], Vec3::UnitZ());
  ASSERT_EQ(probes.size(), 2u);
  EXPECT_NEAR(std::abs(probes[0].x() - 0.5), std::abs(probes[1].x() - 0.5), 1e-12);
  EXPECT_LT(probes[0].x() * probes[1].x(), 0.25 + 1e-9);  // on either side of x = 0.5
}

TEST(DiscontinuityMesh, SplitAlongALineRefusesSlivers) {
  const Polygon square = testing::rect_z(0, 0, 1, 1, 0, true);
  const auto cut = split_along_line(square, Vec3(0.3, 0, 0), Vec3(1, 0, 0), 1e-4);
  ASSERT_TRUE(cut.has_value());
  EXPECT_NEAR(polygon_area(cut->first), 0.7, 1e-12);  // the side the normal faces
  EXPECT_NEAR(polygon_area(cut->second), 0.3, 1e-12);
  EXPECT_FALSE(split_along_line(square, Vec3(0.99995, 0, 0), Vec3(1, 0, 0), 1e-4).has_value());
  EXPECT_FALSE(split_along_line(square, Vec3(2, 0, 0), Vec3(1, 0, 0), 1e-4).has_value());
}

}  // namespace
}  // namespace imrad
