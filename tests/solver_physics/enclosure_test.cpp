// Global illumination against exact references: in a closed box of uniform reflectance ρ lit
// by a source of flux Φ, the area-mean illuminance is Φ / (A (1 − ρ)) (every lumen is
// reflected until absorbed). The relative error of the mean equals the unshot residue ratio,
// so the solves here converge to 2e-3; the tolerances then bound the kernels' energy error.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>

#include "solver/shooting/residues.hpp"
#include "solver/shooting/shooting.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

double area_mean_lux(const ImState& state) {
  double flux = 0.0, area = 0.0;
  for (const ReceiverSurface& r : state.prepared().receivers()) {
    area += r.area_m2;
    for (std::size_t l = 0; l < state.layer_count(); ++l)
      if (const InteractionMesh* m = state.mesh(static_cast<int>(l), r.surface_id))
        flux += weighted_flux_lm(*m, {1.0}, {1.0});
  }
  return flux / area;
}

Scene box_scene(double rho, bool layer_per_face, std::vector<double> band_rho = {}) {
  Scene scene = testing::grey_scene();
  if (!band_rho.empty()) {
    scene.spectrum.bands_nm = {460, 550, 610};
    scene.spectrum.photopic_weights = {0.1, 0.6, 0.3};
  }
  Material m;
  m.name = "paint";
  m.reflectance = band_rho.empty() ? std::vector<double>{rho} : band_rho;
  scene.materials.push_back(m);
  testing::add_inward_box(scene, 3.0, 2.0, 2.5, layer_per_face);
  testing::add_isotropic(scene, Vec3(1.1, 0.8, 1.7), 100.0, "lamp");
  scene.solver.convergence = 2e-3;
  scene.solver.min_sample_distance = 0.1;
  return scene;
}

struct Case {
  double rho;
  bool layer_per_face;
};

class Enclosure : public ::testing::TestWithParam<Case> {};

TEST_P(Enclosure, AreaMeanIlluminanceIsFluxOverAbsorption) {
  const Case c = GetParam();
  const Scene scene = box_scene(c.rho, c.layer_per_face);
  ImState state(scene, scene.solver);
  std::vector<double> ratios;
  ShootingOptions options;
  options.progress = [&](const ProgressEvent& e) { ratios.push_back(e.residue_ratio); };
  solve(state, options);
  const double phi = 4 * std::numbers::pi * 100.0;
  const double area = 2 * (3.0 * 2.0 + 3.0 * 2.5 + 2.0 * 2.5);
  const double expected = phi / (area * (1 - c.rho));
  ASSERT_LT(state.stats().convergence_ratio, 2e-3 * 1.0001);
  // Residue below 2e-3 plus the transport kernels' error (measured 0.2–0.3%, SPEC asks 1%).
  EXPECT_NEAR(area_mean_lux(state), expected, 0.01 * expected) << "rho " << c.rho;
  // The residue ratio falls overall: the last is far below the first.
  ASSERT_GT(ratios.size(), 2u);
  EXPECT_LT(ratios.back(), 0.05 * ratios.front());
  // A closed box lets nothing escape: what the layers sent arrived somewhere (1%).
  const auto& energy = state.stats().energy_lm;
  EXPECT_NEAR(energy.at("escaped"), 0.0, 0.01 * phi);
  EXPECT_NEAR(energy.at("balance_error"), 0.0, 1e-3 * phi);
}

INSTANTIATE_TEST_SUITE_P(Rho, Enclosure,
                         ::testing::Values(Case{0.5, false}, Case{0.5, true}, Case{0.9, false}));

TEST(EnclosureBands, EachBandFollowsItsOwnReflectance) {
  const std::vector<double> rho = {0.2, 0.5, 0.8};
  const Scene scene = box_scene(0.0, false, rho);
  ImState state(scene, scene.solver);
  ASSERT_EQ(state.prepared().bands(), 3);
  ShootingOptions options;
  solve(state, options);
  const double phi = 4 * std::numbers::pi * 100.0;
  const double area = 2 * (3.0 * 2.0 + 3.0 * 2.5 + 2.0 * 2.5);
  std::vector<double> flux(3, 0.0);
  for (const ReceiverSurface& r : state.prepared().receivers())
    for (std::size_t l = 0; l < state.layer_count(); ++l)
      if (const InteractionMesh* m = state.mesh(static_cast<int>(l), r.surface_id)) {
        std::vector<double> f(3);
        m->integrate(f);
        for (int b = 0; b < 3; ++b)
          flux[static_cast<std::size_t>(b)] += f[static_cast<std::size_t>(b)];
      }
  // A grey source has its photometric flux in every band (SPEC.md §2 spectrum). The stop
  // criterion is photometric, so the brightest band (ρ = 0.8) converges least: 1.5%.
  for (int b = 0; b < 3; ++b) {
    const double expected = phi / (area * (1 - rho[static_cast<std::size_t>(b)]));
    EXPECT_NEAR(flux[static_cast<std::size_t>(b)] / area, expected, 0.015 * expected)
        << "band " << b;
  }
}

TEST(Shooting, ResultDoesNotDependOnThreadCountOrStartingThreshold) {
  const Scene scene = box_scene(0.6, true);
  auto run = [&](int threads, double coarsest) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(threads));
    ImState state(scene, scene.solver);
    ShootingOptions options;
    options.coarsest_threshold = coarsest;
    solve(state, options);
    return area_mean_lux(state);
  };
  const double one = run(1, 0.16);
  EXPECT_EQ(one, run(2, 0.16));  // bit for bit: meshes are built independently per receiver
  const double fine_start = run(2, 0.01);
  EXPECT_NEAR(one, fine_start, 0.005 * one);  // within the convergence tolerance
}

}  // namespace
}  // namespace imrad
