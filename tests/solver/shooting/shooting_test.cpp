// Quick shooting checks (also run under ASan): exact form factor between facing plates, and
// grey scenes computed in one band.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/shooting/residues.hpp"
#include "solver/shooting/shooting.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

Scene grey_box(double rho) {
  Scene scene = testing::grey_scene();
  Material m;
  m.name = "paint";
  m.reflectance = {rho};
  scene.materials.push_back(m);
  testing::add_inward_box(scene, 3.0, 2.0, 2.5, false);
  testing::add_isotropic(scene, Vec3(1.1, 0.8, 1.7), 100.0, "lamp");
  return scene;
}

TEST(GreyScene, IsComputedInOneBand) {
  Scene scene = grey_box(0.5);
  scene.spectrum.bands_nm = {460, 550, 610};
  scene.spectrum.photopic_weights = {0.1, 0.6, 0.3};
  scene.materials[0].reflectance = {0.5, 0.5, 0.5};
  scene.luminaires[0].spectrum = {1.0, 1.0, 1.0};
  ImState state(scene, scene.solver);
  EXPECT_EQ(state.prepared().bands(), 1);
  EXPECT_EQ(state.stats().skipped.bands_collapsed, 2u);
}

TEST(FacingPlates, MeanIlluminanceIsExitanceTimesFormFactor) {
  Scene scene = testing::grey_scene();
  Material emitter{"emitter", {0.0}, 1000.0, false, 1.0};
  Material receiver{"receiver", {0.5}, 0.0, false, 1.0};
  scene.materials = {emitter, receiver};
  scene.layers = {Layer{"top"}, Layer{"bottom"}};
  scene.surfaces.push_back(testing::make_surface(0, testing::rect_z(0, 0, 1, 1, 1.0, false), 0, 0));
  scene.surfaces.push_back(testing::make_surface(1, testing::rect_z(0, 0, 1, 1, 0.0, true), 1, 1));
  scene.solver.min_sample_distance = 0.05;
  ImState state(scene, scene.solver);
  solve(state, ShootingOptions{});
  const InteractionMesh* m = state.mesh(0, 1);
  ASSERT_NE(m, nullptr);
  const double mean = weighted_flux_lm(*m, {1.0}, {1.0});
  // F = 0.19982; the mesh holds exact values at its vertices, its linear reconstruction
  // meets the 1% criterion, and the area mean of a smooth field is far better than that.
  EXPECT_NEAR(mean, 1000.0 * testing::parallel_plates(1, 1, 1),
              0.002 * 1000.0 * testing::parallel_plates(1, 1, 1));
}

}  // namespace
}  // namespace imrad
