// The HR baseline (solver/hr) against closed forms: energy balance of a closed box, the form
// factor between facing plates, and link bookkeeping. HR is piecewise constant with form
// factors averaged over each receiver leaf, so its tolerances are wider than IM's; each says
// why. Pointwise convergence at a corner: hr_convergence_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/hr/hr_solution.hpp"
#include "solver/hr/hr_solver.hpp"
#include "solver/shooting/im_state.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

const HrSolveResult& hr_data(const ImState& state) {
  const auto* solution = dynamic_cast<const HrSolution*>(state.surface_solution());
  EXPECT_NE(solution, nullptr);
  return solution->data();
}

// Σ_leaves A E over the receivers of `surfaces` (all when empty), lm, first band.
double leaf_flux_lm(const ImState& state, const std::vector<int>& surfaces = {}) {
  const HrHierarchy& h = hr_data(state).hierarchy;
  double flux = 0.0;
  for (std::size_t n = 0; n < h.size(); ++n) {
    const HrNode& node = h.node(static_cast<std::int32_t>(n));
    if (!node.leaf()) continue;
    if (!surfaces.empty() &&
        std::find(surfaces.begin(), surfaces.end(), node.surface) == surfaces.end())
      continue;
    flux += node.area_m2 * h.irradiance(static_cast<std::int32_t>(n))[0];
  }
  return flux;
}

Scene box_scene(double rho) {
  Scene scene = testing::grey_scene();
  Material m;
  m.name = "paint";
  m.reflectance = {rho};
  scene.materials.push_back(m);
  testing::add_inward_box(scene, 3.0, 2.0, 2.5, true);
  testing::add_isotropic(scene, Vec3(1.1, 0.8, 1.7), 100.0, "lamp");
  scene.solver.min_sample_distance = 0.1;
  return scene;
}

class HrEnclosure : public ::testing::TestWithParam<double> {};

TEST_P(HrEnclosure, AreaMeanIlluminanceIsFluxOverAbsorption) {
  const double rho = GetParam();
  const Scene scene = box_scene(rho);
  ImState state(scene, scene.solver);
  HrSettings settings = hr_settings_from(scene.solver);
  settings.convergence = 1e-3;
  state.set_surface_solution(solve_hr(state.prepared(), settings, {}, state.stats()));
  const double phi = 4 * std::numbers::pi * 100.0;
  const double area = 2 * (3.0 * 2.0 + 3.0 * 2.5 + 2.0 * 2.5);
  const double expected = phi / (area * (1 - rho));
  EXPECT_EQ(state.stats().stop_reason, "converged");
  // Direct flux: the area mean of exact point values at stratified samples (error ~0.1%);
  // each bounce: Σ_p F(centroid_q → p) over a closed box is 1 up to the spread of F over the
  // receiver, which BF refinement bounds by ε = 1% of E_ref per link. Measured −0.19% (ρ 0.5)
  // and +0.26% (ρ 0.8, where the 1/(1−ρ) bounces amplify it); 1% is SPEC's bound and would
  // still catch a missing bounce (ρ 0.5: one bounce fewer is −12%).
  EXPECT_NEAR(leaf_flux_lm(state) / area, expected, 0.01 * expected) << "rho " << rho;
  // The direct light alone: Φ lands somewhere on the closed box (measured +0.02%; 0.2%
  // bounds the stratified-sample integration of E over the leaves).
  double direct_lm = 0.0;
  for (const HrSourceLink& link : hr_data(state).source_links)
    direct_lm += hr_data(state).hierarchy.node(link.receiver).area_m2 *
                 static_cast<double>(link.irradiance[0]);
  EXPECT_NEAR(direct_lm, phi, 0.002 * phi);
}

INSTANTIATE_TEST_SUITE_P(Rho, HrEnclosure, ::testing::Values(0.5, 0.8));

TEST(HrFacingPlates, MeanIlluminanceIsExitanceTimesFormFactor) {
  Scene scene = testing::grey_scene();
  Material emitter{"emitter", {0.0}, 1000.0, false, 1.0};
  Material receiver{"receiver", {0.5}, 0.0, false, 1.0};
  scene.materials = {emitter, receiver};
  scene.layers = {Layer{"top"}, Layer{"bottom"}};
  scene.surfaces.push_back(testing::make_surface(0, testing::rect_z(0, 0, 1, 1, 1.0, false), 0, 0));
  scene.surfaces.push_back(testing::make_surface(1, testing::rect_z(0, 0, 1, 1, 0.0, true), 1, 1));
  scene.solver.min_sample_distance = 0.02;
  scene.solver.relative_error = 0.002;
  ImState state(scene, scene.solver);
  state.set_surface_solution(
      solve_hr(state.prepared(), hr_settings_from(scene.solver), {}, state.stats()));
  const double expected = 1000.0 * testing::parallel_plates(1, 1, 1);  // F = 0.19982
  // Point-to-polygon form factors at the leaves' quadrature points are exact; their area mean
  // converges as the leaves shrink (midpoint rule, O(h²)): measured +0.013% at ε = 0.2%,
  // bound 0.2%.
  EXPECT_NEAR(leaf_flux_lm(state, {1}), expected, 0.002 * expected);
  // Links are stored and counted: the bookkeeping the benchmark reports.
  const Stats& stats = state.stats();
  EXPECT_EQ(stats.method, "hr");
  EXPECT_EQ(stats.links, hr_data(state).links.size() + hr_data(state).source_links.size());
  EXPECT_GT(hr_data(state).links.size(), 16u);  // refined: more than root × root
  EXPECT_GT(stats.memory_bytes.links, 0u);
}

TEST(HrRefinement, SmallerThresholdMakesMoreLinksAndSmallerError) {
  Scene scene = box_scene(0.5);
  const double phi = 4 * std::numbers::pi * 100.0;
  const double area = 2 * (3.0 * 2.0 + 3.0 * 2.5 + 2.0 * 2.5);
  const double expected = phi / (area * 0.5);
  std::vector<std::size_t> links;
  std::vector<double> errors;
  for (const double epsilon : {0.2, 0.01}) {
    scene.solver.relative_error = epsilon;
    ImState state(scene, scene.solver);
    state.set_surface_solution(
        solve_hr(state.prepared(), hr_settings_from(scene.solver), {}, state.stats()));
    links.push_back(state.stats().links);
    errors.push_back(std::abs(leaf_flux_lm(state) / area - expected) / expected);
  }
  EXPECT_GT(links[1], 4 * links[0]);
  EXPECT_LT(errors[1], errors[0]);
}

}  // namespace
}  // namespace imrad
