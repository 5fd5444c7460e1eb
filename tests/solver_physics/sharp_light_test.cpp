// Sharp light on the surfaces users see (result.vtm's fields), against closed forms, with
// discontinuity meshing and without it. A point source's shadow edge is a jump; the sun's is
// a penumbra of its 0.53° disc. Everything is black, so the fields are the direct light alone.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "solver/analysis/surface_points.hpp"
#include "solver/kernels/sky_kernel.hpp"
#include "solver/photometry/cie_sky.hpp"
#include "solver/results/results_builder.hpp"
#include "solver/shooting/sharp_shadows.hpp"
#include "solver/shooting/shooting.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

std::vector<double> surface_values(const Scene& scene, const std::vector<Vec3>& points,
                                   const std::string& array) {
  ImState state(scene, scene.solver);
  solve(state, ShootingOptions{});
  std::vector<SurfacePoint> on_floor;
  for (const Vec3& p : points) on_floor.push_back(SurfacePoint{{p, Vec3::UnitZ()}, 0});
  return result_values_at(build_result(state), on_floor, array);
}

// A bulb of 1000 cd at (0, 0, 2) over a black 1 m plate at height 1 ([-0.5, 0.5]²): its
// shadow on the black floor is the square |x|, |y| < 1.
Scene plate_under_bulb(const std::string& discontinuities) {
  Scene scene = testing::grey_scene();
  scene.materials = {Material{"black", {0.0}, 0.0, false, 1.0}};
  scene.layers = {Layer{"floor"}, Layer{"plate"}};
  scene.surfaces.push_back(testing::make_surface(0, testing::rect_z(-3, -3, 3, 3, 0, true), 0, 0));
  scene.surfaces.push_back(
      testing::make_surface(1, testing::rect_z(-0.5, -0.5, 0.5, 0.5, 1.0, true), 1, 0));
  testing::add_isotropic(scene, Vec3(0, 0, 2), 1000.0, "bulb");
  scene.solver.discontinuity_meshing = discontinuities;
  return scene;
}

// Points on the floor across the shadow's edge x = 1, at y = 0.37 (off the mesh's midlines).
std::vector<Vec3> across_the_plate_shadow() {
  std::vector<Vec3> out;
  for (double d : {-0.1, -0.03, -0.01, -0.003, 0.003, 0.01, 0.03, 0.1})
    out.push_back(Vec3(1.0 + d, 0.37, 0.0));
  return out;
}

double bulb_lux(const Vec3& p) {
  if (std::abs(p.x()) < 1.0 && std::abs(p.y()) < 1.0) return 0.0;
  const double d2 = p.x() * p.x() + p.y() * p.y() + 4.0;
  return 1000.0 * 2.0 / std::pow(d2, 1.5);  // I cos θ / d²
}

// Largest error across the points, relative to the unshadowed light there.
double worst_relative_error(const std::vector<Vec3>& points, const std::vector<double>& values,
                            double (*exact)(const Vec3&), double (*unshadowed)(const Vec3&),
                            const char* label) {
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double error = std::abs(values[i] - exact(points[i])) / unshadowed(points[i]);
    std::cout << "[ measured ] " << label << " x " << points[i].x() << ": " << values[i]
              << " lx, exact " << exact(points[i]) << "\n";
    worst = std::max(worst, error);
  }
  return worst;
}

double bulb_unshadowed(const Vec3& p) {
  return 1000.0 * 2.0 / std::pow(p.x() * p.x() + p.y() * p.y() + 4.0, 1.5);
}

TEST(SharpLight, APlateCastsItsFourEdgesOnTheFloorAndNoneOnItself) {
  const Scene scene = plate_under_bulb("on");
  ImState state(scene, scene.solver);
  const SharpShadows sharp(state.emitter_set(scene.find_layer("bulb"), true), state.prepared());
  const auto& receivers = state.prepared().receivers();
  const DiscontinuityLines on_floor = sharp.lines_on(receivers[0]);
  ASSERT_EQ(on_floor.size(), 4u);
  for (const DiscontinuityLine& line : on_floor) {
    EXPECT_TRUE(line.value_jump);
    // The projection of a plate edge from the bulb: a side of the square |x|, |y| = 1.
    for (const Vec3& p : {line.a, line.b}) {
      EXPECT_NEAR(std::max(std::abs(p.x()), std::abs(p.y())), 1.0, 1e-9);
      EXPECT_NEAR(p.z(), 0.0, 1e-12);
    }
    EXPECT_NEAR((line.b - line.a).norm(), 2.0, 1e-9);
  }
  EXPECT_TRUE(sharp.lines_on(receivers[1]).empty());
  // Off: no lines at all.
  const Scene off = plate_under_bulb("off");
  ImState off_state(off, off.solver);
  EXPECT_TRUE(
      SharpShadows(off_state.emitter_set(off.find_layer("bulb"), true), off_state.prepared())
          .empty());
}

TEST(SharpLight, APointSourceShadowEdgeIsSharpOnTheSurface) {
  // The floor's mesh is split along the edge with one-sided corners: at 3 mm from it the field
  // is the closed form to the interpolation of 1/d³ over a patch (1% allowed; measured below
  // 0.5%). Without, the bintree stops at 10 cm and interpolates across the jump.
  const std::vector<Vec3> points = across_the_plate_shadow();
  const double on =
      worst_relative_error(points, surface_values(plate_under_bulb("on"), points, "E_bulb"),
                           bulb_lux, bulb_unshadowed, "on");
  const double off =
      worst_relative_error(points, surface_values(plate_under_bulb("off"), points, "E_bulb"),
                           bulb_lux, bulb_unshadowed, "off");
  EXPECT_LT(on, 0.01);
  EXPECT_GT(off, 0.1);
}

// The sun at 60° due south through a 2 m roof window [0,2]² at z = 3 into a black room: the
// window's edge x = 0 casts the patch's west edge on the floor along x = −s_x 3 / s_z.
constexpr double kDirectNormalLux = 50000.0, kSunAltitudeDeg = 60.0;

Scene roof_window(const std::string& discontinuities) {
  Scene scene = testing::grey_scene();
  scene.materials = {Material{"black", {0.0}, 0.0, false, 1.0},
                     Material{"glazing", {0.0}, 0.0, true, 1.0}};
  scene.layers = {Layer{"floor"}, Layer{"roof"}, Layer{"window"}, Layer{"sky"}, Layer{"sun"}};
  const auto add = [&](const Polygon& p, int layer, int material) {
    scene.surfaces.push_back(
        testing::make_surface(static_cast<int>(scene.surfaces.size()), p, layer, material));
  };
  add(testing::rect_z(-4, -2, 6, 6, 0.0, true), 0, 0);
  add(testing::rect_z(-4, -2, 6, 0, 3.0, false), 1, 0);
  add(testing::rect_z(-4, 2, 6, 6, 3.0, false), 1, 0);
  add(testing::rect_z(-4, 0, 0, 2, 3.0, false), 1, 0);
  add(testing::rect_z(2, 0, 6, 2, 3.0, false), 1, 0);
  add(testing::rect_z(0, 0, 2, 2, 3.0, false), 2, 1);
  SkySpec sky;
  sky.type = 0;
  sky.diffuse_horizontal_lux = 0.0;
  sky.ground_reflectance = 0.0;
  SunSpec sun;
  sun.altitude_deg = kSunAltitudeDeg;
  sun.azimuth_deg = 180.0;
  sun.direct_normal_lux = kDirectNormalLux;
  sky.sun = sun;
  scene.sky = sky;
  scene.solver.discontinuity_meshing = discontinuities;
  return scene;
}

Vec3 sun_direction() {
  const Scene scene = roof_window("on");
  ImState state(scene, scene.solver);
  return state.prepared().sky()->sun_direction();
}

// The visible fraction of a uniform disc of angular radius α beyond a straight edge, at a
// signed offset u (lit side positive) from the edge's central projection: a circular
// segment, f = 1/2 + (t √(1 − t²) + asin t) / π with t = u / (L tan α), L the path length.
double sun_lux_at(double u) {
  const Vec3 s = sun_direction();
  const double path_m = 3.0 / s.z();
  const double radius_m = path_m * std::tan(kSunAngularRadiusDeg * std::numbers::pi / 180.0);
  const double t = std::clamp(u / radius_m, -1.0, 1.0);
  const double fraction = 0.5 + (t * std::sqrt(1.0 - t * t) + std::asin(t)) / std::numbers::pi;
  return kDirectNormalLux * s.z() * fraction;
}

TEST(SharpLight, TheSunPatchEdgeFollowsThePenumbraOfTheDisc) {
  // Along y = 1 (mid-patch), across the west edge. Outside the 3 cm penumbra the field is the
  // closed form to the disc's stratified sampling (1% allowed); inside, the mesh is linear
  // between the umbra's, the centre's and the penumbra's lines, which misses the circular
  // segment's bow by up to 5.5% of full sun (7% allowed). Without discontinuity meshing a
  // 10 cm patch spans the edge.
  const Vec3 s = sun_direction();
  const double edge_x = -s.x() * 3.0 / s.z();
  const double edge_y_shift = -s.y() * 3.0 / s.z();
  std::vector<Vec3> outside, inside;
  for (double u : {-0.1, -0.05, -0.025, 0.025, 0.05, 0.1})
    outside.push_back(Vec3(edge_x + u, 1.0 + edge_y_shift, 0.0));
  for (double u : {-0.008, 0.0, 0.008}) inside.push_back(Vec3(edge_x + u, 1.0 + edge_y_shift, 0.0));
  const auto error = [&](const std::vector<Vec3>& points, const std::string& mode) {
    const std::vector<double> values = surface_values(roof_window(mode), points, "E_sun");
    double worst = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double exact = sun_lux_at(points[i].x() - edge_x);
      std::cout << "[ measured ] " << mode << " u " << points[i].x() - edge_x << ": " << values[i]
                << " lx, exact " << exact << "\n";
      worst = std::max(worst, std::abs(values[i] - exact) / (kDirectNormalLux * s.z()));
    }
    return worst;
  };
  EXPECT_LT(error(outside, "on"), 0.01);
  EXPECT_LT(error(inside, "on"), 0.07);
  EXPECT_GT(error(outside, "off"), 0.05);
}

}  // namespace
}  // namespace imrad
