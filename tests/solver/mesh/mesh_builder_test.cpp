#include "solver/mesh/mesh_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "tests/solver/mesh/function_source.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

using testing::FunctionSource;

const std::vector<Polygon> kFloor = {testing::rect_z(0, 0, 2, 1, 0, true)};

TEST(MeshBuilder, LinearIlluminanceNeedsNoRefinement) {
  FunctionSource source([](const Vec3& p) { return 100.0 + 40.0 * p.x() - 25.0 * p.y(); });
  RefinementSettings settings;
  MeshBuildCounters counters;
  const InteractionMesh mesh =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), source, settings, counters);
  EXPECT_EQ(mesh.nodes().size(), 1u);
  EXPECT_GT(counters.sample_points, 0u);  // the criterion was actually tested
  EXPECT_LE(counters.sample_points, static_cast<std::uint64_t>(settings.max_samples_per_patch));
}

TEST(MeshBuilder, RefinesAlongAShadowEdgeAndNotOverSmoothLight) {
  // Full light for x > 0.77, a tenth of it in the shadow: a step across the line x = 0.77.
  const double edge_x = 0.77;
  FunctionSource source([&](const Vec3& p) { return p.x() > edge_x ? 500.0 : 50.0; });
  RefinementSettings settings;
  settings.min_sample_distance_m = 0.05;
  MeshBuildCounters counters;
  const InteractionMesh mesh =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), source, settings, counters);
  int max_depth_at_edge = 0, max_depth_away = 0;
  double largest_at_edge = 0.0, largest_away = 0.0;
  mesh.for_each_leaf([&](std::size_t leaf) {
    const Polygon p = mesh.node_polygon(leaf);
    double lo = 1e9, hi = -1e9;
    for (const Vec3& v : p) {
      lo = std::min(lo, v.x());
      hi = std::max(hi, v.x());
    }
    const bool straddles = lo < edge_x && hi > edge_x;
    const int depth = mesh.node(leaf).depth;
    const double area = polygon_area(p);
    if (straddles) {
      max_depth_at_edge = std::max(max_depth_at_edge, depth);
      largest_at_edge = std::max(largest_at_edge, area);
    } else if (lo > edge_x + 0.2 || hi < edge_x - 0.2) {
      max_depth_away = std::max(max_depth_away, depth);
      largest_away = std::max(largest_away, area);
    }
  });
  EXPECT_GT(max_depth_at_edge, max_depth_away + 2);
  // Patches on the edge stop once they are about the sample spacing across.
  EXPECT_LT(largest_at_edge, 4 * 0.05 * 0.05 * 4);
  EXPECT_GT(largest_away, 0.05);  // far from the edge patches stay large
}

TEST(MeshBuilder, RespectsMaxSamplesPerPatch) {
  FunctionSource source([](const Vec3& p) { return 10.0 + p.x() * p.x(); });
  RefinementSettings settings;
  settings.max_samples_per_patch = 5;
  settings.relative_error = 0.5;  // a loose threshold: the root passes
  MeshBuildCounters counters;
  const InteractionMesh mesh =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), source, settings, counters);
  ASSERT_EQ(mesh.nodes().size(), 1u);
  EXPECT_EQ(counters.sample_points, 5u);
  EXPECT_EQ(mesh.node(0).samples, 5u);
}

TEST(MeshBuilder, QuadraticLightConvergesToThreshold) {
  // E = 100 (1 + x²): the linear reconstruction error falls as patches shrink; every leaf's
  // interpolant must meet the 1% criterion at its own centroid (not a sample point).
  FunctionSource source([](const Vec3& p) { return 100.0 * (1.0 + p.x() * p.x()); });
  RefinementSettings settings;
  settings.min_sample_distance_m = 0.02;
  MeshBuildCounters counters;
  const InteractionMesh mesh =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), source, settings, counters);
  EXPECT_GT(mesh.leaf_count(), 4u);
  double worst = 0.0;
  mesh.for_each_leaf([&](std::size_t leaf) {
    const Vec3 c = polygon_centroid(mesh.node_polygon(leaf));
    double e = 0.0;
    mesh.interpolate(leaf, c, std::span<double>(&e, 1));
    const double exact = 100.0 * (1.0 + c.x() * c.x());
    worst = std::max(worst, std::abs(e - exact) / exact);
  });
  // The criterion holds at samples; at centroids it may exceed slightly, bounded by 2×.
  EXPECT_LT(worst, 0.02);
}

TEST(MeshBuilder, CandidateSamplesLieInsideThePolygon) {
  const Polygon tri = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  const auto samples = candidate_samples(tri, Vec3::UnitZ(), 200);
  EXPECT_GT(samples.size(), 60u);  // about half of the bounding square
  for (const Vec3& s : samples) {
    EXPECT_GT(s.x(), 0.0);
    EXPECT_GT(s.y(), 0.0);
    EXPECT_LT(s.x() + s.y(), 1.0);
    EXPECT_DOUBLE_EQ(s.z(), 0.0);
  }
}

}  // namespace
}  // namespace imrad

namespace imrad {
namespace {

using Box3 = Eigen::AlignedBox3d;

// A rebuild after a local change (a new shadow in a box of the floor) keeps the patches
// outside the box and equals a full build of the changed light: the same nodes and, at points
// all over, the same interpolated values (up to where a shared vertex was first evaluated, 1e-5
// m inside one patch or another: 1e-6 relative on this smooth field), from fewer evaluations:
// the box is 4.5% of the floor, but the patches above it (root and ancestors) sample again and
// the new shadow's outline is refined (measured: 40% of a full build's).
TEST(MeshBuilder, ARebuildKeepsThePatchesAChangeCannotReachAndEqualsAFullBuild) {
  const auto before = [](const Vec3& p) {
    return (p.x() > 0.77 ? 500.0 : 50.0) + 80.0 * p.x() * p.x() + 30.0 * p.y();
  };
  const Box3 changed(Vec3(1.45, 0.35, -1.0), Vec3(1.75, 0.65, 1.0));
  const auto after = [&](const Vec3& p) {
    const double r = (p - Vec3(1.6, 0.5, 0.0)).norm();
    return before(p) * (r < 0.12 ? 0.2 : 1.0);
  };
  RefinementSettings settings;
  settings.min_sample_distance_m = 0.02;
  MeshBuildCounters counters;
  FunctionSource old_source(before), full_source(after), rebuild_source(after);
  const InteractionMesh old =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), old_source, settings, counters);
  const InteractionMesh full =
      build_interaction_mesh(kFloor, Vec3::UnitZ(), full_source, settings, counters);
  const auto unchanged = [&](const Polygon& polygon) {
    Box3 b;
    for (const Vec3& v : polygon) b.extend(v);
    return !b.intersects(changed);
  };
  const InteractionMesh rebuilt = rebuild_interaction_mesh(
      old, kFloor, Vec3::UnitZ(), rebuild_source, settings, counters, unchanged);
  EXPECT_GT(full.nodes().size(), old.nodes().size());  // the shadow was refined
  EXPECT_EQ(rebuilt.nodes().size(), full.nodes().size());
  EXPECT_LT(rebuild_source.evaluated, full_source.evaluated / 2) << full_source.evaluated;
  std::vector<double> a(1), b(1);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 20; ++j) {
      const Vec3 p(0.025 + 0.05 * i, 0.025 + 0.05 * j, 0.0);
      full.interpolate(full.find_leaf(0, p), p, a);
      rebuilt.interpolate(rebuilt.find_leaf(0, p), p, b);
      EXPECT_NEAR(b[0], a[0], 1e-6 * a[0]) << p.transpose();
    }
  double flux_full = 0.0, flux_rebuilt = 0.0;
  full.integrate(std::span<double>(&flux_full, 1));
  rebuilt.integrate(std::span<double>(&flux_rebuilt, 1));
  EXPECT_NEAR(flux_rebuilt, flux_full, 1e-6 * flux_full);
}

}  // namespace
}  // namespace imrad
