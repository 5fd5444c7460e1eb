#include "solver/shooting/residues.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "solver/mesh/mesh_builder.hpp"
#include "solver/mesh/union_mesh.hpp"
#include "tests/solver/mesh/function_source.hpp"
#include "tests/solver/mesh/test_fields.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

using testing::bump;
using testing::flux;
using testing::FunctionSource;
using testing::step;

ReceiverSurface floor_receiver(double rho) {
  ReceiverSurface r;
  r.normal = Vec3::UnitZ();
  r.pieces = {testing::rect_z(0, 0, 2, 1, 0, true)};
  r.area_m2 = 2.0;
  r.reflectance = {rho};
  return r;
}

InteractionMesh build(const ReceiverSurface& r, const std::function<double(const Vec3&)>& f) {
  FunctionSource source(f);
  MeshBuildCounters counters;
  return build_interaction_mesh(r.pieces, r.normal, source, RefinementSettings{}, counters);
}

// Crosses `bump` (above it beyond x ≈ 1.2): |IM − RM| is not IM − RM.
double ramp(const Vec3& p) {
  return 80.0 + 160.0 * p.x();
}

// The definition: ρ × the mean over each leaf of the union of both trees of |IM − RM| at its
// vertices, times the leaf's area (the mesh's flux-corrected values).
ResidualFlux by_union(const InteractionMesh& im, const InteractionMesh& rm,
                      const ReceiverSurface& r) {
  ResidualFlux out;
  for_each_union_leaf(
      r.pieces, r.normal, {&im, &rm}, 1,
      [&](const UnionLeaf& leaf) {
        const std::size_t nv = leaf.polygon.size();
        double a = 0.0, s = 0.0;
        for (std::size_t v = 0; v < nv; ++v) {
          const double d = leaf.values[v] - leaf.values[nv + v];
          a += std::abs(d);
          s += d;
        }
        out.absolute_lm +=
            r.reflectance[0] * polygon_area(leaf.polygon) * a / static_cast<double>(nv);
        out.signed_lm +=
            r.reflectance[0] * polygon_area(leaf.polygon) * s / static_cast<double>(nv);
      },
      true);
  return out;
}

TEST(Residues, WalkingBothTreesGivesTheResidueOfTheirUnion) {
  const ReceiverSurface r = floor_receiver(0.6);
  const std::vector<double> weights{1.0};
  for (const auto& [im_field, rm_field] :
       std::vector<std::pair<double (*)(const Vec3&), double (*)(const Vec3&)>>{
           {bump, step}, {step, bump}, {bump, ramp}, {ramp, bump}, {bump, bump}}) {
    const InteractionMesh im = build(r, im_field);
    const InteractionMesh rm = build(r, rm_field);
    const ResidualFlux walked = residual_flux(&im, &rm, r, weights);
    const ResidualFlux expected = by_union(im, rm, r);
    // 1e-9: the same sums in the same order; only the leaf polygons' coordinates may differ in
    // the last bits (the union re-splits the pieces, the walk reads the trees' vertices).
    EXPECT_NEAR(walked.absolute_lm, expected.absolute_lm, 1e-9 * (1.0 + expected.absolute_lm));
    EXPECT_NEAR(walked.signed_lm, expected.signed_lm, 1e-9 * (1.0 + expected.absolute_lm));
  }
}

TEST(Residues, IsTheFluxDifferenceWhereOneFieldStaysAboveTheOther) {
  // bump > step everywhere: ρ∫|IM − RM| = ρ(∫IM − ∫RM). The leaves are rectangles, where the
  // vertex mean integrates a linear field exactly, so the two sides agree to rounding (1e-9)
  // unless a leaf is visited twice or missed.
  const ReceiverSurface r = floor_receiver(0.5);
  const InteractionMesh im = build(r, bump);
  const InteractionMesh rm = build(r, step);
  ASSERT_GT(im.leaf_count(), 4u);
  ASSERT_GT(rm.leaf_count(), 4u);
  const ResidualFlux res = residual_flux(&im, &rm, r, {1.0});
  const double expected = 0.5 * (flux(im) - flux(rm));
  EXPECT_NEAR(res.absolute_lm, expected, 1e-9 * expected);
  EXPECT_NEAR(res.signed_lm, expected, 1e-9 * expected);
  // Swapped: the same residue, the opposite signed flux.
  const ResidualFlux swapped = residual_flux(&rm, &im, r, {1.0});
  EXPECT_NEAR(swapped.absolute_lm, expected, 1e-9 * expected);
  EXPECT_NEAR(swapped.signed_lm, -expected, 1e-9 * expected);
  // One side absent: its flux, through ρ.
  EXPECT_NEAR(residual_flux(&im, nullptr, r, {1.0}).absolute_lm, 0.5 * flux(im), 1e-9 * flux(im));
  EXPECT_NEAR(residual_flux(nullptr, &rm, r, {1.0}).signed_lm, -0.5 * flux(rm), 1e-9 * flux(rm));
}

TEST(Residues, OfTwoEqualMeshesIsZero) {
  const ReceiverSurface r = floor_receiver(0.7);
  const InteractionMesh im = build(r, bump);
  const ResidualFlux res = residual_flux(&im, &im, r, {1.0});
  EXPECT_EQ(res.absolute_lm, 0.0);
  EXPECT_EQ(res.signed_lm, 0.0);
}

}  // namespace
}  // namespace imrad
