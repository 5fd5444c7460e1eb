// The path-traced reference (solver/reference) against closed forms. Its values are Monte
// Carlo estimates, so the checks are in standard errors (4σ: a false failure once in ~16000
// runs, and the seed is fixed) plus a bound on the standard error itself.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>

#include "solver/reference/path_tracer.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

Material paint(const std::string& name, double rho, double exitance_lm_m2 = 0.0) {
  return Material{name, {rho}, exitance_lm_m2, false, 1.0};
}

ReferenceResult trace(const Scene& scene, const std::vector<ProbePoint>& points, int samples,
                      std::uint64_t seed = 7) {
  const PreparedScene state(scene, scene.solver);
  ReferenceSettings settings;
  settings.samples = samples;
  settings.seed = seed;
  return trace_reference(state, points, settings);
}

TEST(ReferenceDirect, IsotropicSourceOverAFloorIsInverseSquareCosine) {
  // Light that leaves the floor never returns (nothing above it): E = I cos θ / r² exactly,
  // and next-event estimation of a point source has no variance.
  Scene scene = testing::grey_scene();
  scene.materials = {paint("floor", 0.5)};
  scene.layers = {Layer{"floor"}};
  scene.surfaces.push_back(
      testing::make_surface(0, testing::rect_z(-5, -5, 5, 5, 0.0, true), 0, 0));
  testing::add_isotropic(scene, Vec3(0, 0, 2), 100.0, "lamp");
  const std::vector<ProbePoint> points = {{Vec3(0, 0, 0), Vec3(0, 0, 1)},
                                          {Vec3(1.5, 0, 0), Vec3(0, 0, 1)},
                                          {Vec3(0, 0, 1), Vec3(0, 0, -1)}};  // faces away
  const ReferenceResult r = trace(scene, points, 64);
  EXPECT_NEAR(r.total_lux[0], 100.0 / 4.0, 1e-9 * 25.0);
  EXPECT_NEAR(r.total_lux[1], 100.0 * 2.0 / std::pow(2.5, 3), 1e-9);
  EXPECT_NEAR(r.total_stderr_lux[0], 0.0, 1e-9);
  // The downward-facing point sees only the lit floor: E = ∫ L cos dω > 0, never the lamp.
  EXPECT_GT(r.total_lux[2], 0.0);
  EXPECT_GT(r.total_stderr_lux[2], 0.0);
}

TEST(ReferenceFurnace, UniformlyEmittingClosedBoxGivesExitanceOverAbsorption) {
  // Every face emits M and reflects ρ: the radiosity is uniform, B = M / (1 − ρ), and any
  // point inside receives E = B whatever its orientation (the furnace test). Exercises
  // luminous-surface next events, bounces and Russian roulette together.
  Scene scene = testing::grey_scene();
  const double m = 100.0, rho = 0.6;
  scene.materials = {paint("glow", rho, m)};
  testing::add_inward_box(scene, 3.0, 2.0, 2.5, true);
  const std::vector<ProbePoint> points = {{Vec3(1.5, 1.0, 0.0), Vec3(0, 0, 1)},
                                          {Vec3(0.2, 1.9, 1.0), Vec3(1, 0, 0)},
                                          {Vec3(1.0, 1.0, 1.2), Vec3(0.6, 0, -0.8)}};
  const ReferenceResult r = trace(scene, points, 8192);
  const double expected = m / (1.0 - rho);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(r.total_lux[i], expected, 4.0 * r.total_stderr_lux[i]) << "point " << i;
    EXPECT_LT(r.total_stderr_lux[i], 0.01 * expected) << "point " << i;
    double sum = 0.0;
    for (const double v : r.lux[i]) sum += v;
    EXPECT_NEAR(sum, r.total_lux[i], 1e-9 * expected);  // layers add up to the total
  }
}

// Form factor from a point to a parallel a × b rectangle at distance c, centred above it
// (four corner rectangles of Howell's point-to-rectangle factor).
double point_to_centred_rectangle(double a, double b, double c) {
  const double x = a / (2 * c), y = b / (2 * c);
  const double corner = (x / std::sqrt(1 + x * x) * std::atan(y / std::sqrt(1 + x * x)) +
                         y / std::sqrt(1 + y * y) * std::atan(x / std::sqrt(1 + y * y))) /
                        (2 * std::numbers::pi);
  return 4 * corner;
}

TEST(ReferenceLuminousSurface, PlateAboveAPointGivesExitanceTimesFormFactor) {
  Scene scene = testing::grey_scene();
  scene.materials = {paint("emitter", 0.0, 1000.0), paint("receiver", 0.0)};
  scene.layers = {Layer{"top"}, Layer{"bottom"}};
  scene.surfaces.push_back(testing::make_surface(0, testing::rect_z(0, 0, 1, 2, 1.0, false), 0, 0));
  scene.surfaces.push_back(testing::make_surface(1, testing::rect_z(0, 0, 1, 2, 0.0, true), 1, 1));
  const ReferenceResult r = trace(scene, {{Vec3(0.5, 1.0, 0.0), Vec3(0, 0, 1)}}, 16384);
  const double expected = 1000.0 * point_to_centred_rectangle(1.0, 2.0, 1.0);
  EXPECT_NEAR(r.total_lux[0], expected, 4.0 * r.total_stderr_lux[0]);
  EXPECT_LT(r.total_stderr_lux[0], 0.005 * expected);
}

TEST(ReferenceDeterminism, SameSeedSameNumbersAnyThreadCount) {
  Scene scene = testing::grey_scene();
  scene.materials = {paint("paint", 0.5)};
  testing::add_inward_box(scene, 3.0, 2.0, 2.5, false);
  testing::add_isotropic(scene, Vec3(1.1, 0.8, 1.7), 100.0, "lamp");
  const std::vector<ProbePoint> points = {{Vec3(1.5, 1.0, 0.0), Vec3(0, 0, 1)}};
  const ReferenceResult a = trace(scene, points, 512, 3);
  ReferenceResult b;
  {
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    b = trace(scene, points, 512, 3);
  }
  const ReferenceResult c = trace(scene, points, 512, 4);
  EXPECT_EQ(a.total_lux[0], b.total_lux[0]);
  EXPECT_NE(a.total_lux[0], c.total_lux[0]);
  // Two seeds agree within their errors (5σ of the difference).
  EXPECT_NEAR(a.total_lux[0], c.total_lux[0],
              5.0 * std::hypot(a.total_stderr_lux[0], c.total_stderr_lux[0]));
}

}  // namespace
}  // namespace imrad
