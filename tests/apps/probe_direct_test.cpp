// imrad probe on closed-form direct-light cases (issue acceptance: within 1%; the kernels are
// exact, so the tolerances here are far tighter and say why).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <numbers>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "tests/apps/cli_runner.hpp"

namespace imrad {
namespace {

using testing::read_csv;
using testing::run_imrad;
using testing::scratch_dir;
using testing::write_file;

double corner_parallel(double a, double b, double c) {
  const double A = a / c, B = b / c;
  return (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
          B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
         (2 * std::numbers::pi);
}

const char* kFloor =
    R"({"polygon": [[-5,-5,0],[5,-5,0],[5,5,0],[-5,5,0]], "layer": "floor", "material": "grey"})";

TEST(ProbeDirect, IsotropicAndLambertianPointSources) {
  const auto dir = scratch_dir("probe_point");
  write_file(dir / "scene.json", std::string(R"({
    "materials": {"grey": {"reflectance": 0.5}},
    "geometry": [)") + kFloor + R"(],
    "luminaires": [
      {"name": "iso", "layer": "iso", "photometry": {"type": "isotropic", "candela": 1000},
       "position": [0, 0, 2]},
      {"name": "lam", "layer": "lam", "photometry": {"type": "lambertian", "candela": 500},
       "position": [1, 1, 3], "aim": [0, 0, -1]}]
  })");
  std::string points = "x,y,z,nx,ny,nz\n";
  const std::vector<std::array<double, 6>> pts = {{0, 0, 0, 0, 0, 1},
                                                  {1.5, -0.5, 0, 0, 0, 1},
                                                  {-2, 3, 0, 0, 0, 1},
                                                  {0.5, 0.5, 1, 1, 0, 0},
                                                  {2, 1, 0.5, 0, 0, 1}};
  for (const auto& p : pts)
    points += std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]) + "," +
              std::to_string(p[3]) + "," + std::to_string(p[4]) + "," + std::to_string(p[5]) + "\n";
  write_file(dir / "points.csv", points);
  const auto r =
      run_imrad("probe '" + (dir / "scene.json").string() + "' --points '" +
                    (dir / "points.csv").string() + "' -o '" + (dir / "out.csv").string() + "'",
                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto csv = read_csv(dir / "out.csv");
  ASSERT_EQ(csv.rows.size(), pts.size());
  EXPECT_EQ(csv.header[0], "id");
  EXPECT_EQ(csv.header[4], "E_total");
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d p(pts[i][0], pts[i][1], pts[i][2]), n(pts[i][3], pts[i][4], pts[i][5]);
    const Eigen::Vector3d d_iso = Eigen::Vector3d(0, 0, 2) - p;
    const double e_iso = std::max(0.0, 1000.0 * n.dot(d_iso.normalized()) / d_iso.squaredNorm());
    const Eigen::Vector3d d_lam = Eigen::Vector3d(1, 1, 3) - p;
    const double cos_gamma = d_lam.normalized().z();  // angle from nadir
    const double e_lam =
        std::max(0.0, 500.0 * cos_gamma * n.dot(d_lam.normalized()) / d_lam.squaredNorm());
    // Isotropic: exact up to rounding. Lambertian: the built-in table is linear between its
    // tabulated angles, an error below 1e-4 of the peak.
    EXPECT_NEAR(csv.at(i, "E_iso"), e_iso, 1e-6 * e_iso + 1e-9) << "point " << i;
    EXPECT_NEAR(csv.at(i, "E_lam"), e_lam, 1e-4 * 500.0 / d_lam.squaredNorm()) << "point " << i;
    EXPECT_NEAR(csv.at(i, "E_total"), csv.at(i, "E_iso") + csv.at(i, "E_lam"), 1e-6);
  }
}

TEST(ProbeDirect, LuminousRectangleOntoParallelAndPerpendicularPlanes) {
  const auto dir = scratch_dir("probe_panel");
  // A 2 × 1 m panel at z = 2 facing down, exitance 3000 lm/m².
  write_file(dir / "scene.json", std::string(R"({
    "materials": {"grey": {"reflectance": 0.5}, "panel": {"reflectance": 0, "exitance_lm_m2": 3000}},
    "geometry": [)") + kFloor + R"(,
      {"polygon": [[0,0,2],[0,1,2],[2,1,2],[2,0,2]], "layer": "panel", "material": "panel"}]
  })");
  // Parallel: below the corner at depth 2 (closed form), below the centre (superposition),
  // and a point in the panel's own plane.
  write_file(dir / "points.csv", "0,0,0,0,0,1\n1,0.5,0,0,0,1\n1,0.5,1.5,0,0,1\n2.5,0.5,2,-1,0,0\n");
  const auto r =
      run_imrad("probe '" + (dir / "scene.json").string() + "' --points '" +
                    (dir / "points.csv").string() + "' -o '" + (dir / "out.csv").string() + "'",
                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto csv = read_csv(dir / "out.csv");
  const double m = 3000.0;
  // The unoccluded form factor is exact (Lambert); nothing blocks, so 1e-9 relative.
  EXPECT_NEAR(csv.at(0, "E_panel"), m * corner_parallel(2, 1, 2), 1e-9 * m);
  EXPECT_NEAR(csv.at(1, "E_panel"), m * 4 * corner_parallel(1, 0.5, 2), 1e-9 * m);
  EXPECT_NEAR(csv.at(2, "E_panel"), m * 4 * corner_parallel(1, 0.5, 0.5), 1e-9 * m);
  // A point in the panel's own plane (z = 2) sees it edge-on: zero.
  EXPECT_NEAR(csv.at(3, "E_panel"), 0.0, 1e-9 * m);
}

TEST(ProbeDirect, PerpendicularPlaneClosedForm) {
  const auto dir = scratch_dir("probe_perp");
  // Panel 1 × 1 at z = 1 facing down over [0,1]²; a point at the origin on the wall x = 0,
  // looking +x, sees it at right angles with one panel edge in its own plane.
  write_file(dir / "scene.json", std::string(R"({
    "materials": {"grey": {"reflectance": 0.5}, "panel": {"reflectance": 0, "exitance_lm_m2": 1000}},
    "geometry": [)") + kFloor + R"(,
      {"polygon": [[0,0,1],[0,1,1],[1,1,1],[1,0,1]], "layer": "panel", "material": "panel"}]
  })");
  write_file(dir / "points.csv", "0,0,0,1,0,0\n");
  const auto r =
      run_imrad("probe '" + (dir / "scene.json").string() + "' --points '" +
                    (dir / "points.csv").string() + "' -o '" + (dir / "out.csv").string() + "'",
                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto csv = read_csv(dir / "out.csv");
  // Closed form for a point below a corner of a perpendicular rectangle whose edge lies in the
  // point's plane: F = (1/2π)[atan B − atan(B/√(1+A²))/√(1+A²)], A = depth/h, B = width/h
  // (checked against a 1500² midpoint sum to 1e-8). The kernel is exact: 1e-9 relative.
  const double A = 1.0, B = 1.0;
  const double f = (std::atan(B) - std::atan(B / std::sqrt(1 + A * A)) / std::sqrt(1 + A * A)) /
                   (2 * std::numbers::pi);
  EXPECT_NEAR(csv.at(0, "E_panel"), 1000.0 * f, 1e-9 * 1000.0);
}

TEST(ProbeDirect, OccluderUmbraIsDarkAndLitSideIsExact) {
  const auto dir = scratch_dir("probe_occ");
  write_file(dir / "scene.json", std::string(R"({
    "materials": {"grey": {"reflectance": 0.5}, "panel": {"reflectance": 0, "exitance_lm_m2": 2000}},
    "geometry": [)") + kFloor + R"(,
      {"polygon": [[-0.5,-0.5,1],[0.5,-0.5,1],[0.5,0.5,1],[-0.5,0.5,1]], "layer": "occ", "material": "grey"},
      {"polygon": [[-0.1,-0.1,2.5],[-0.1,0.1,2.5],[0.1,0.1,2.5],[0.1,-0.1,2.5]], "layer": "panel", "material": "panel"}],
    "luminaires": [{"name": "bulb", "layer": "bulb", "photometry": {"type": "isotropic", "candela": 1000},
                    "position": [0, 0, 2]}]
  })");
  write_file(dir / "points.csv", "0,0,0,0,0,1\n0.3,-0.4,0,0,0,1\n3,0,0,0,0,1\n");
  const auto r =
      run_imrad("probe '" + (dir / "scene.json").string() + "' --points '" +
                    (dir / "points.csv").string() + "' -o '" + (dir / "out.csv").string() + "'",
                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto csv = read_csv(dir / "out.csv");
  EXPECT_EQ(csv.at(0, "E_bulb"), 0.0);
  EXPECT_EQ(csv.at(1, "E_bulb"), 0.0);
  EXPECT_EQ(csv.at(0, "E_panel"), 0.0);
  // Outside the shadow the source is exact; the CSV holds 9 significant digits.
  EXPECT_NEAR(csv.at(2, "E_bulb"), 1000.0 * 2.0 / std::pow(9.0 + 4.0, 1.5), 1e-8 * 42.67);
  EXPECT_GT(csv.at(2, "E_panel"), 0.0);
}

}  // namespace
}  // namespace imrad
