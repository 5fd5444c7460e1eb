// One bounce from a non-uniformly lit floor against an independent integral. A 6 × 4 × 3 m
// room, floor ρ 0.5, every other face black, a Lambertian downlight (I = I0 cos γ) 0.1 m below
// the ceiling: the floor's illuminance is I0 h² / d⁴, strongly peaked below the lamp, and
// the light the floor reflects to a point p (its normal down) is
//   E(p) = ∫ (ρ/π) E_floor(y) cos θ_y cos θ_p / r² dA,
// integrated here by the midpoint rule on 2.5 mm cells (its error is below 1e-5 for points a
// metre or more from the floor). The floor's interaction meshes hold E_floor to the
// refinement threshold; what is tested is the gather of the reflected light from them.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "solver/results/results_builder.hpp"
#include "solver/shooting/shooting.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

constexpr double kW = 6.0, kD = 4.0, kH = 3.0, kRho = 0.5, kPeakCandela = 1000.0;
const Vec3 kLamp(3.0, 2.0, 2.9);

Scene floor_room() {
  Scene scene = testing::grey_scene();
  scene.materials = {Material{"floor", {kRho}, 0.0, false, 1.0},
                     Material{"black", {0.0}, 0.0, false, 1.0}};
  testing::add_inward_box(scene, kW, kD, kH, true);
  for (InputSurface& s : scene.surfaces)
    s.material = scene.layers[static_cast<std::size_t>(s.layer)].name == "floor" ? 0 : 1;
  scene.layers.push_back(Layer{"lamp"});
  Luminaire lamp;
  lamp.name = "lamp";
  lamp.layer = static_cast<int>(scene.layers.size() - 1);
  lamp.photometry = lambertian_photometry(kPeakCandela);
  lamp.position = kLamp;
  lamp.spectrum = {1.0};
  scene.luminaires.push_back(lamp);
  return scene;
}

// The reflected illuminance at p (normal -z) by quadrature of the closed-form floor field.
double one_bounce_lux(const Vec3& p) {
  constexpr int kNx = 2400, kNy = 1600;
  const double dx = kW / kNx, dy = kD / kNy, h = kLamp.z();
  double sum = 0.0;
  for (int i = 0; i < kNx; ++i)
    for (int j = 0; j < kNy; ++j) {
      const Vec3 y((i + 0.5) * dx, (j + 0.5) * dy, 0.0);
      const double d2 = (y - kLamp).squaredNorm();
      const double floor_lux = kPeakCandela * h * h / (d2 * d2);
      const double r2 = (y - p).squaredNorm();
      sum += floor_lux * p.z() * p.z() / (r2 * r2);
    }
  return kRho / std::numbers::pi * sum * dx * dy;
}

std::vector<ProbePoint> probes() {
  const Vec3 down = -Vec3::UnitZ();
  return {{Vec3(3.0, 2.0, 2.95), down},
          {Vec3(1.0, 1.0, 2.95), down},
          {Vec3(3.0, 2.0, 1.0), down},
          {Vec3(4.5, 3.0, 1.0), down}};
}

std::vector<double> floor_light(const ImState& state) {
  const ProbeResult r = probe(state, probes());
  std::size_t column = 0;
  while (column < r.layer_names.size() && r.layer_names[column] != "floor") ++column;
  EXPECT_LT(column, r.layer_names.size());
  std::vector<double> out;
  for (const auto& row : r.lux) out.push_back(row.at(column));
  return out;
}

void expect_one_bounce_within(double relative_error, double tolerance) {
  Scene scene = floor_room();
  scene.solver.relative_error = relative_error;
  ImState state(scene, scene.solver);
  solve(state, ShootingOptions{});
  const std::vector<double> got = floor_light(state);
  const std::vector<ProbePoint> points = probes();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double expected = one_bounce_lux(points[i].position);
    std::cout << "[ measured ] relative_error " << relative_error << ", point " << i << ": "
              << got[i] << " lx, integral " << expected << " lx, "
              << 100.0 * (got[i] / expected - 1.0) << "%\n";
    EXPECT_NEAR(got[i], expected, tolerance * expected) << "point " << i;
  }
}

TEST(Interreflection, OneBounceFromAPooledFloorMatchesTheIntegral) {
  // The gather's uniformity rule is 2 × relative_error: its error bound scales with it
  // (measured: −0.11% to −0.50% at 1%). The floor's own meshes add up to a few 0.01% here.
  expect_one_bounce_within(0.01, 0.007);
}

TEST(Interreflection, OneBounceConvergesAsTheSettingsTighten) {
  // At half the threshold the rule halves (measured: −0.06% to −0.26%).
  expect_one_bounce_within(0.005, 0.0035);
}

TEST(Interreflection, MeanExitanceOnFarNodesAloneBiasesTheBounceLow) {
  // The rule tested above is what removes the bias: without it (far nodes at their mean
  // exitance whatever its spread) the point under the lamp comes out more than 1% low.
  const Scene scene = floor_room();
  ImState state(scene, scene.solver);
  GatherSettings mean_only = state.gather();
  mean_only.uniformity = 1e300;
  state.set_gather(mean_only);
  solve(state, ShootingOptions{});
  const double expected = one_bounce_lux(probes()[0].position);
  EXPECT_LT(floor_light(state)[0], 0.99 * expected);
}

}  // namespace
}  // namespace imrad
