// The path-traced reference's next events towards the sun's patches (solver/reference/
// sun_patch_sampler, docs/maintainer/reference.md) against a closed form: the sun through a roof
// window lights a rectangle on the floor uniformly; every other surface is black and the sky and
// the ground are dark, so a probe out of the sun receives only the rectangle's reflection, E = ρ
// E_dn (n·s) τ · F(probe → rectangle), F by Lambert's polygon formula. Equal paths with the patch
// events off (PathSettings::sun_patches) give the same value with ≥ 2× the error.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/kernels/polygon_form_factor.hpp"
#include "solver/reference/path_tracer.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

constexpr double kDirectNormalLux = 50000.0;

struct SunlitScene {
  std::vector<double> reflectance;  // of the rectangle, per band
  double transmittance = 0.8;       // of the window
  // The roof's part east of the window, [2,6] × [0,2], left open (no portal there).
  bool open_east = false;
  // The lit rectangle, well inside the window's parallel image on the floor ([0,2] × [1.73,
  // 3.73] for the sun at 60° from the south through the 2 m window 3 m up): its 0.3 m margin
  // is 19× the 16 mm penumbra of the sun's 0.53° disc, so the rectangle is lit uniformly.
  Polygon rectangle = testing::rect_z(0.3, 2.03, 1.7, 3.43, 0.0, true);
};

// Roof (black, facing down) with a window portal [0,2]² at z = 3, the rectangle below it.
Scene sunlit_rectangle_scene(const SunlitScene& setup) {
  const std::vector<double>& rectangle_reflectance = setup.reflectance;
  Scene scene = testing::grey_scene();
  const std::size_t bands = rectangle_reflectance.size();
  if (bands == 3) {
    scene.spectrum.bands_nm = {450, 550, 650};
    scene.spectrum.photopic_weights = {0.2, 0.7, 0.1};
    scene.spectrum.declared = true;
  }
  scene.materials = {
      Material{"black", std::vector<double>(bands, 0.0), 0.0, false, 1.0},
      Material{"paint", rectangle_reflectance, 0.0, false, 1.0},
      Material{"glazing", std::vector<double>(bands, 0.0), 0.0, true, setup.transmittance}};
  scene.layers = {Layer{"roof"}, Layer{"patch"}, Layer{"window"}, Layer{"sky"}, Layer{"sun"}};
  const auto add = [&](const Polygon& p, int layer, int material) {
    scene.surfaces.push_back(
        testing::make_surface(static_cast<int>(scene.surfaces.size()), p, layer, material));
  };
  add(testing::rect_z(-4, -4, 6, 0, 3.0, false), 0, 0);
  add(testing::rect_z(-4, 2, 6, 8, 3.0, false), 0, 0);
  add(testing::rect_z(-4, 0, 0, 2, 3.0, false), 0, 0);
  if (!setup.open_east) add(testing::rect_z(2, 0, 6, 2, 3.0, false), 0, 0);
  add(testing::rect_z(0, 0, 2, 2, 3.0, false), 2, 2);  // the portal faces down, into the room
  add(setup.rectangle, 1, 1);
  SkySpec sky;
  sky.type = 0;
  sky.diffuse_horizontal_lux = 0.0;  // a dark sky and ground: the sun only
  sky.ground_reflectance = 0.0;
  SunSpec sun;
  sun.altitude_deg = 60.0;
  sun.azimuth_deg = 180.0;
  sun.direct_normal_lux = kDirectNormalLux;
  sky.sun = sun;
  scene.sky = sky;
  return scene;
}

// Probes in the room whose normals face away from the sun (n·s < 0): no direct sun, all three
// see the rectangle from different sides.
const std::vector<ProbePoint> kProbes = {{Vec3(1.0, 2.73, 2.6), Vec3(0, 0, -1)},
                                         {Vec3(3.0, 2.73, 0.5), Vec3(-1, 0, 0)},
                                         {Vec3(1.0, 5.0, 1.0), Vec3(0, -0.6, -0.8)}};

ReferenceResult trace(const PreparedScene& state, bool sun_patches) {
  ReferenceSettings settings;
  settings.samples = 262144;             // 0.2% standard errors, about 1 s per test
  settings.target_relative_error = 0.0;  // equal paths for both estimators
  settings.seed = 11;
  settings.path.sun_patches = sun_patches;
  return trace_reference(state, kProbes, settings);
}

// ρ E_dn (n·s) τ F: the rectangle is a Lambertian emitter of radiance L = ρ E / π, and E at a
// probe is π L F.
double expected_lux(const PreparedScene& state, const ProbePoint& p, const SunlitScene& setup,
                    double photometric_reflectance) {
  const double cos_sun = state.sky()->sun_direction().z();
  return photometric_reflectance * kDirectNormalLux * cos_sun * setup.transmittance *
         point_polygon_form_factor(p.position, p.normal, setup.rectangle);
}

int column_of(const ReferenceResult& r, const std::string& name) {
  for (std::size_t c = 0; c < r.layer_names.size(); ++c)
    if (r.layer_names[c] == name) return static_cast<int>(c);
  return -1;
}

// `error_gain`: at least this ratio of standard errors without / with the patch events (0: no
// check); `relative_error`: the largest standard error with them, relative to the value.
void expect_closed_form(const SunlitScene& setup, double photometric_reflectance,
                        double error_gain = 2.0, double relative_error = 0.005) {
  const Scene scene = sunlit_rectangle_scene(setup);
  const PreparedScene state(scene, scene.solver);
  ASSERT_NE(state.sky(), nullptr);
  ASSERT_TRUE(state.sky()->has_sun());
  const ReferenceResult with = trace(state, true);
  const ReferenceResult without = trace(state, false);
  const int patch = column_of(with, "patch"), sun = column_of(with, "sun");
  ASSERT_GE(patch, 0);
  ASSERT_GE(sun, 0);
  for (std::size_t i = 0; i < kProbes.size(); ++i) {
    const double expected = expected_lux(state, kProbes[i], setup, photometric_reflectance);
    ASSERT_GT(expected, 1.0) << "probe " << i;
    ASSERT_LT(state.sky()->sun_direction().dot(kProbes[i].normal), 0.0) << "probe " << i;
    // 4σ (a false failure once in ~16000 runs; the seed is fixed) plus 1e-4 relative: the two
    // strategies' MIS weights are evaluated with the ray offsets (2e-6 of the scene) and
    // Embree's single-precision hit distances, so they sum to 1 only to about 1e-5.
    EXPECT_NEAR(with.total_lux[i], expected, 4.0 * with.total_stderr_lux[i] + 1e-4 * expected)
        << "probe " << i;
    EXPECT_NEAR(without.total_lux[i], expected, 4.0 * without.total_stderr_lux[i] + 1e-4 * expected)
        << "probe " << i;
    // All of it arrives from the rectangle, the first surface seen: its layer's column.
    EXPECT_NEAR(with.lux[i][static_cast<std::size_t>(patch)], with.total_lux[i], 1e-9 * expected);
    EXPECT_EQ(with.lux[i][static_cast<std::size_t>(sun)], 0.0);
    // The patch events at equal paths: at least error_gain × smaller standard error.
    EXPECT_LT(error_gain * with.total_stderr_lux[i], without.total_stderr_lux[i]) << "probe " << i;
    EXPECT_LT(with.total_stderr_lux[i], relative_error * expected) << "probe " << i;
  }
}

TEST(ReferenceSunPatches, SunlitRectangleGivesReflectanceTimesIrradianceTimesFormFactor) {
  expect_closed_form(SunlitScene{{0.6}}, 0.6);
}

TEST(ReferenceSunPatches, SpectralBandsWeighReflectanceByPhotopicWeights) {
  // Three bands: the estimate is photometric, Σ w_b ρ_b times the grey closed form.
  expect_closed_form(SunlitScene{{0.3, 0.6, 0.8}}, 0.2 * 0.3 + 0.7 * 0.6 + 0.1 * 0.8);
}

TEST(ReferenceSunPatches, SunThroughAPortalAndPastItIsCountedOnce) {
  // Half the rectangle is lit through the window (τ = 1), half through the open roof beside
  // it, where no patch event can reach: the MIS weights must leave the bounces' full share
  // there, and the uniform E = E_dn (n·s) still gives the closed form. (No gain is asked
  // for: the open half is the bounces' alone; measured 1.1–1.4× here.)
  SunlitScene setup{{0.6}, 1.0, true, testing::rect_z(1.3, 2.03, 2.7, 3.43, 0.0, true)};
  expect_closed_form(setup, 0.6, 0.0, 0.02);
}

}  // namespace
}  // namespace imrad
