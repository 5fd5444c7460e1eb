// HR's surface values converge pointwise as ε falls: two unit squares meeting at a right
// angle (a luminous wall on a floor), the configuration of every corner of a room, where the
// irradiance climbs steeply towards the shared edge. Closed forms: the area-mean form factor of
// perpendicular squares with a common edge (Howell C-14, F = 0.20004) and, at each point, the
// exact point-to-polygon factor (Lambert's formula) the kernels implement.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/analysis/surface_points.hpp"
#include "solver/hr/hr_solution.hpp"
#include "solver/hr/hr_solver.hpp"
#include "solver/kernels/polygon_form_factor.hpp"
#include "solver/results/results_builder.hpp"
#include "solver/shooting/im_state.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

constexpr double kExitance_lm_m2 = 1000.0;

// Howell C-14: from a w × l rectangle to an h × l rectangle sharing its edge of length l at a
// right angle, W = w / l, H = h / l.
double perpendicular_common_edge(double W, double H) {
  const double w2 = W * W, h2 = H * H, s2 = w2 + h2, s = std::sqrt(s2);
  const double log_term = std::log((1 + w2) * (1 + h2) / (1 + s2)) +
                          w2 * std::log(w2 * (1 + s2) / ((1 + w2) * s2)) +
                          h2 * std::log(h2 * (1 + s2) / ((1 + h2) * s2));
  return (W * std::atan(1 / W) + H * std::atan(1 / H) - s * std::atan(1 / s) + 0.25 * log_term) /
         (std::numbers::pi * W);
}

const Polygon kWall = {Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 0, 0)};  // faces +y
const Polygon kFloor = testing::rect_z(0, 0, 1, 1, 0.0, true);                       // faces +z

Scene corner_scene(double epsilon) {
  Scene scene = testing::grey_scene();
  scene.materials = {Material{"emitter", {0.0}, kExitance_lm_m2, false, 1.0},
                     Material{"receiver", {0.5}, 0.0, false, 1.0}};
  scene.layers = {Layer{"wall"}, Layer{"floor"}};
  scene.surfaces.push_back(testing::make_surface(0, kWall, 0, 0));
  scene.surfaces.push_back(testing::make_surface(1, kFloor, 1, 1));
  scene.solver.min_sample_distance = 0.1;
  scene.solver.relative_error = epsilon;
  return scene;
}

struct CornerErrors {
  double rms_relative = 0.0;
  double mean_lux = 0.0;
};

// E on the floor as result.vtm holds it (what the benchmark reads) at a 20 × 20 lattice of cell
// centres (2.5 cm from the edges at the closest), against M · F(point → wall). The wall does
// not reflect (ρ = 0), so that is the whole irradiance.
CornerErrors solve_corner(double epsilon) {
  const Scene scene = corner_scene(epsilon);
  ImState state(scene, scene.solver);
  state.set_surface_solution(
      solve_hr(state.prepared(), hr_settings_from(scene.solver), {}, state.stats()));
  std::vector<SurfacePoint> points;
  constexpr int kLattice = 20;
  for (int i = 0; i < kLattice; ++i)
    for (int j = 0; j < kLattice; ++j)
      points.push_back(SurfacePoint{
          ProbePoint{Vec3((i + 0.5) / kLattice, (j + 0.5) / kLattice, 0.0), Vec3::UnitZ()}, 1});
  const std::vector<double> values = result_values_at(build_result(state), points, "E_total");
  CornerErrors out;
  double sum2 = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double expected =
        kExitance_lm_m2 * point_polygon_form_factor(points[i].probe.position, Vec3::UnitZ(), kWall);
    sum2 += std::pow((values[i] - expected) / expected, 2);
  }
  out.rms_relative = std::sqrt(sum2 / static_cast<double>(points.size()));
  // Σ A E over the floor's leaves / A: the mean the closed form C-14 gives.
  const auto* solution = dynamic_cast<const HrSolution*>(state.surface_solution());
  const HrHierarchy& h = solution->data().hierarchy;
  for (std::size_t n = 0; n < h.size(); ++n) {
    const HrNode& node = h.node(static_cast<std::int32_t>(n));
    if (node.leaf() && node.surface == 1)
      out.mean_lux += node.area_m2 * h.irradiance(static_cast<std::int32_t>(n))[0];
  }
  return out;
}

TEST(HrCorner, ClosedFormOfPerpendicularSquaresIsHowells) {
  // The reference value the issue quotes, to the 5 digits it is quoted with.
  EXPECT_NEAR(perpendicular_common_edge(1.0, 1.0), 0.20004, 5e-6);
}

TEST(HrCorner, SurfaceErrorFallsWithThresholdTowardsClosedForm) {
  std::vector<CornerErrors> runs;
  for (const double epsilon : {0.02, 0.005, 0.00125}) runs.push_back(solve_corner(epsilon));
  for (std::size_t k = 0; k < runs.size(); ++k)
    std::printf("[ corner ] run %zu: RMS %.3f%%, mean E %.3f lux (closed form %.3f)\n", k,
                100.0 * runs[k].rms_relative, runs[k].mean_lux,
                kExitance_lm_m2 * perpendicular_common_edge(1.0, 1.0));
  // Each quartering of ε must take a real step down (by a third at least; measured 2.4%,
  // 0.63%, 0.15%), not stall at a fixed minimum leaf: constant 10 cm leaves with F at their
  // centroids gave 13.7%, 9.7%, 9.3%. 0.5% at ε = 0.125% is 3× the measured error, room for
  // another leaf layout, and far below that floor.
  EXPECT_LT(runs[1].rms_relative, 0.67 * runs[0].rms_relative);
  EXPECT_LT(runs[2].rms_relative, 0.67 * runs[1].rms_relative);
  EXPECT_LT(runs[2].rms_relative, 0.005);
  // The leaves' area mean is M · F_C-14: the F averaged over each receiver leaf integrates the
  // point factor; 0.5% bounds the quadrature of its log singularity at the shared edge.
  const double expected = kExitance_lm_m2 * perpendicular_common_edge(1.0, 1.0);
  EXPECT_NEAR(runs[2].mean_lux, expected, 0.005 * expected);
}

}  // namespace
}  // namespace imrad
