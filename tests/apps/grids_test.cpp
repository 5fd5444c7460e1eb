// Calculation grids end to end: GRID.csv (SPEC.md §4 header, u fastest), GRID.exr (one float
// channel per layer plus E_total) and grids.vtm agree with each other and with a probe.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "io/vtk/exr_writer.hpp"
#include "tests/apps/cli_runner.hpp"

namespace imrad {
namespace {

using testing::read_csv;
using testing::run_imrad;
using testing::scratch_dir;
using testing::write_file;

TEST(Grids, CsvExrAndProbeAgree) {
  const auto dir = scratch_dir("grids");
  // A luminous panel over a floor in a closed box: the grid sees direct and reflected light.
  write_file(dir / "scene.json", R"({
    "materials": {"wall": {"reflectance": 0.5},
                  "panel": {"reflectance": 0.0, "exitance_lm_m2": 2000}},
    "geometry": [
      {"box": {"min": [0, 0, 0], "max": [3, 2, 2.5]}, "inward": true, "layer": "room", "material": "wall"},
      {"polygon": [[1, 0.5, 2.49], [1, 1.5, 2.49], [2, 1.5, 2.49], [2, 0.5, 2.49]], "layer": "panel", "material": "panel"}],
    "grids": [{"name": "desk", "origin": [0.5, 0.5, 0.8], "u": [2, 0, 0], "v": [0, 1, 0],
               "nu": 5, "nv": 3, "normal": [0, 0, 1]}],
    "solver": {"min_sample_distance": 0.1}
  })");
  const auto out = dir / "out";
  auto r = run_imrad(
      "solve '" + (dir / "scene.json").string() + "' -o '" + out.string() + "' --quiet", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"grids.vtm", "desk.csv", "desk.exr"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;

  const auto csv = read_csv(out / "desk.csv");
  ASSERT_EQ(csv.rows.size(), 15u);
  const std::vector<std::string> head = {"x", "y", "z", "nx", "ny", "nz", "E_total"};
  for (std::size_t i = 0; i < head.size(); ++i) EXPECT_EQ(csv.header[i], head[i]);
  // u fastest: row 1 is one step along u (0.5 m in x).
  EXPECT_NEAR(csv.at(1, "x") - csv.at(0, "x"), 0.5, 1e-9);
  EXPECT_NEAR(csv.at(5, "y") - csv.at(0, "y"), 0.5, 1e-9);
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_NEAR(csv.at(i, "E_total"), csv.at(i, "E_panel") + csv.at(i, "E_room"),
                1e-6 * csv.at(i, "E_total"));
    EXPECT_GT(csv.at(i, "E_room"), 0.0);  // reflected light reaches the grid
    EXPECT_GT(csv.at(i, "E_panel"), csv.at(i, "E_room"));
  }

  const ExrImage exr = read_exr_channels(out / "desk.exr");
  EXPECT_EQ(exr.width, 5);
  EXPECT_EQ(exr.height, 3);
  for (const auto& [name, values] : exr.channels) {
    ASSERT_EQ(values.size(), 15u) << name;
    for (std::size_t i = 0; i < values.size(); ++i)
      EXPECT_NEAR(values[i], csv.at(i, name), 1e-5 * (1.0 + csv.at(i, name))) << name;  // float
  }

  // The same points through imrad probe give the same values (one code path, same solve).
  std::string pts;
  for (std::size_t i = 0; i < csv.rows.size(); ++i)
    pts += std::to_string(csv.at(i, "x")) + "," + std::to_string(csv.at(i, "y")) + "," +
           std::to_string(csv.at(i, "z")) + ",0,0,1\n";
  write_file(dir / "pts.csv", pts);
  r = run_imrad("probe '" + (dir / "scene.json").string() + "' --points '" +
                    (dir / "pts.csv").string() + "' -o '" + (dir / "probe.csv").string() +
                    "' --quiet",
                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto probe = read_csv(dir / "probe.csv");
  for (std::size_t i = 0; i < csv.rows.size(); ++i)
    EXPECT_NEAR(probe.at(i, "E_total"), csv.at(i, "E_total"), 1e-6 * csv.at(i, "E_total"));
}

}  // namespace
}  // namespace imrad
