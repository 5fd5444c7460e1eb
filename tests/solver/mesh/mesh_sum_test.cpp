#include "solver/mesh/mesh_sum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "solver/mesh/mesh_builder.hpp"
#include "tests/solver/mesh/function_source.hpp"
#include "tests/solver/mesh/test_fields.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

using testing::bump;
using testing::flux;
using testing::FunctionSource;
using testing::step;

const std::vector<Polygon> kFloor = {testing::rect_z(0, 0, 2, 1, 0, true)};

InteractionMesh build(const std::function<double(const Vec3&)>& f, double floor_lux = 0.0) {
  FunctionSource source(f);
  RefinementSettings settings;
  settings.absolute_floor_lux = floor_lux;
  MeshBuildCounters counters;
  return build_interaction_mesh(kFloor, Vec3::UnitZ(), source, settings, counters);
}

double value(const InteractionMesh& m, const Vec3& p) {
  double v = 0.0;
  m.interpolate(m.find_leaf(0, p), p, std::span<double>(&v, 1));
  return v;
}

TEST(MeshSum, IsTheUnionOfBothTreesAndTheSumOfBothFields) {
  const InteractionMesh a = build(bump);
  const InteractionMesh b = build(step);
  ASSERT_GT(a.leaf_count(), 4u);
  ASSERT_GT(b.leaf_count(), 4u);
  const InteractionMesh s = sum_meshes(a, b);
  // Every node of either tree is in the union, and it splits where either does.
  EXPECT_GE(s.nodes().size(), std::max(a.nodes().size(), b.nodes().size()));
  EXPECT_LT(s.nodes().size(), a.nodes().size() + b.nodes().size());
  // Pointwise: each mesh's own reconstruction, added. 1%: a corner of the union inside a
  // coarse patch of one mesh takes that mesh's computed value where it has a vertex there (a
  // neighbour's corner), which differs from the patch's interpolation by at most the
  // refinement threshold (1%).
  double worst = 0.0;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 10; ++j) {
      const Vec3 p(0.025 + 0.05 * i, 0.05 + 0.1 * j, 0.0);
      const double expected = value(a, p) + value(b, p);
      worst = std::max(worst, std::abs(value(s, p) - expected) / expected);
    }
  EXPECT_LT(worst, 0.01);
  // Flux adds: each leaf's correction makes its flux the two meshes' flux over it, whatever
  // values its corners store. 1e-7: values are stored as floats (corrections blended by the
  // corner values instead missed by 2e-6 here).
  EXPECT_NEAR(flux(s), flux(a) + flux(b), 1e-7 * (flux(a) + flux(b)));
}

TEST(MeshSum, ASignedChangeRefinedToAnAbsoluteFloorCorrectsTheMesh) {
  // IM of a field, then ΔIM of a change (signed, crossing zero) refined to 1% of IM's mean:
  // IM + ΔIM must differ from IM by the change, within 2% of the mean (1%, the threshold,
  // at the samples; twice that between them, where the criterion does not look).
  const InteractionMesh before = build(bump);
  const auto change = [](const Vec3& p) { return 25.0 * std::sin(2.5 * (p.x() - 1.0)); };
  const double mean = flux(before) / 2.0;
  const InteractionMesh delta = build(change, mean);
  const InteractionMesh after = sum_meshes(before, delta);
  for (int i = 0; i < 20; ++i) {
    const Vec3 p(0.05 + 0.1 * i, 0.37, 0.0);
    EXPECT_NEAR(value(after, p) - value(before, p), change(p), 0.02 * mean) << p.x();
  }
  // Without the floor, the relative test on values near zero refines much further.
  EXPECT_GT(build(change).nodes().size(), 2 * delta.nodes().size());
}

TEST(MeshSum, RefusesMeshesOfDifferentSurfaces) {
  const InteractionMesh a = build(bump);
  FunctionSource source(step);
  MeshBuildCounters counters;
  const std::vector<Polygon> two = {testing::rect_z(0, 0, 1, 1, 0, true),
                                    testing::rect_z(1, 0, 2, 1, 0, true)};
  const InteractionMesh b =
      build_interaction_mesh(two, Vec3::UnitZ(), source, RefinementSettings{}, counters);
  EXPECT_THROW(sum_meshes(a, b), std::invalid_argument);
}

}  // namespace
}  // namespace imrad
