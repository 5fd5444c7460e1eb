// imrad check and solve warn of likely mistakes, one line each, and still exit 0; check prints
// each luminaire's flux and peak intensity.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "tests/apps/cli_runner.hpp"

namespace imrad {
namespace {

using testing::read_file;
using testing::run_imrad;
using testing::scratch_dir;
using testing::write_file;

// A 3 × 2 × 2.5 m room (inward box, `scale` times that) with `geometry_extra` appended to its
// geometry and `extra` to its JSON (luminaires, sky, ...). (A stream: GCC 12 warns falsely on
// long chains of string concatenation.)
std::string room(const std::string& geometry_extra, const std::string& extra, double scale = 1) {
  std::ostringstream s;
  s << R"({"materials": {"paint": {"reflectance": 0.5}, "glass": {"portal": true}},)"
    << R"( "geometry": [{"box": {"min": [0,0,0], "max": [)" << 3 * scale << "," << 2 * scale << ","
    << 2.5 * scale << R"(]}, "inward": true, "layer": "room", "material": "paint"})"
    << geometry_extra << "]" << extra << "}";
  return s.str();
}

std::string lamp(const std::string& position, const std::string& more = "") {
  std::ostringstream s;
  s << R"(, "luminaires": [{"name": "lamp", "layer": "lamp", "photometry": {"type": )"
    << R"("isotropic", "candela": 100}, "position": )" << position << more << "}]";
  return s.str();
}

struct CheckResult : testing::CommandResult {
  std::filesystem::path dir;
};

CheckResult check(const std::string& scene, const std::string& name) {
  const auto dir = scratch_dir("warn_" + name);
  write_file(dir / "scene.json", scene);
  CheckResult r{run_imrad("check '" + (dir / "scene.json").string() + "'", dir), dir};
  return r;
}

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(CheckWarnings, AGoodSceneHasNoneAndItsLuminairesFluxAndPeak) {
  const auto dir = scratch_dir("warn_good");
  const auto r =
      run_imrad("check '" + std::string(IMRAD_SOURCE_DIR) + "/data/scenes/occluder.json'", dir);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  const std::string out = read_file(dir / "stdout.txt");
  // Isotropic 1000 cd: 4π · 1000 lm.
  EXPECT_NE(out.find("luminaire 'bulb' (layer bulb): 1.257e+04 lm, peak 1000 cd"),
            std::string::npos)
      << out;
}

TEST(CheckWarnings, NoLightSource) {
  const auto r = check(room("", ""), "dark");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.err.find("imrad: warning: no light source"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST(CheckWarnings, CoordinatesInMillimetres) {
  const auto r = check(room("", lamp("[1500, 1000, 1200]"), 1000.0), "mm");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.err.find("m across: if its coordinates are millimetres"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST(CheckWarnings, LuminaireOutsideItsRoom) {
  const auto r = check(room("", lamp("[5, 1, 1]")), "outside");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.err.find("luminaire 'lamp' at (5, 1, 1) sees the back"), std::string::npos) << r.err;
  // Inside: no warning.
  EXPECT_EQ(check(room("", lamp("[1, 1, 1]")), "inside").err, "");
}

TEST(CheckWarnings, LumensFarFromTheFilesFlux) {
  const auto r = check(room("", lamp("[1, 1, 1]", R"(, "lumens": 10000)")), "lumens");
  EXPECT_EQ(r.status, 0);
  // 100 cd isotropic is 1257 lm: 10 000 lm is 7.96 times that.
  EXPECT_NE(r.err.find("lumens 1e+04 is 7.958 times the flux"), std::string::npos) << r.err;
  EXPECT_EQ(check(room("", lamp("[1, 1, 1]", R"(, "lumens": 1500)")), "lumens_ok").err, "");
}

TEST(CheckWarnings, APortalThatLetsLightIntoNothing) {
  const auto r = check(
      room(
          R"(, {"polygon": [[100,0,1],[101,0,1],[101,0,2],[100,0,2]], "layer": "window", "material": "glass"})",
          lamp("[1, 1, 1]") + R"(, "sky": {"type": 12, "diffuse_horizontal_lux": 10000})"),
      "portal");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.err.find("/geometry/1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("reaches nothing"), std::string::npos) << r.err;
}

// A rug drawn on the floor and a doubled floor tile: each pair once, the covering face first.
TEST(CheckWarnings, FacesOverlappingInOnePlaneEachPairOnce) {
  const std::string rug =
      R"(, {"polygon": [[1,0.5,0],[2,0.5,0],[2,1.5,0],[1,1.5,0]], "layer": "rug", )"
      R"("material": "paint"})";
  const std::string tile =
      R"(, {"polygon": [[2.5,0,2.5],[2.5,0.5,2.5],[3,0.5,2.5],[3,0,2.5]], "layer": "tiles", )"
      R"("material": "paint"})";
  const auto r = check(room(rug + tile + tile, lamp("[1.5, 1, 2]")), "coplanar");
  EXPECT_EQ(r.status, 0);
  // Origins name the scene file by its path.
  EXPECT_NE(r.err.find("imrad: warning: faces " + (r.dir / "scene.json").string() +
                       ":/geometry/1 (layer rug) and "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("/scene.json:/geometry/0 (-z) (layer room) overlap in one plane over 1 m²: "
                       "the first covers the second there, which neither receives nor reflects "
                       "light\n"),
            std::string::npos)
      << r.err;
  // The tile doubled: the later covers the earlier, and both cover the ceiling.
  EXPECT_NE(
      r.err.find("/scene.json:/geometry/3 (layer tiles) and " + (r.dir / "scene.json").string() +
                 ":/geometry/2 (layer tiles) overlap in one plane over 0.25 m²"),
      std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("/scene.json:/geometry/2 (layer tiles) and " +
                       (r.dir / "scene.json").string() + ":/geometry/0 (+z) (layer room) overlap"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(lines(r.err), 4) << r.err;
}

TEST(CheckWarnings, SolvePrintsThemToo) {
  const auto dir = scratch_dir("warn_solve");
  write_file(dir / "scene.json", room("", lamp("[5, 1, 1]")));
  const auto r = run_imrad(
      "solve '" + (dir / "scene.json").string() + "' -o '" + (dir / "out").string() + "' --quiet",
      dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("imrad: warning: luminaire 'lamp'"), std::string::npos) << r.err;
}

// A solve cut off by its iteration budget says so, exits 0 and leaves a readable result.
TEST(CheckWarnings, ASolveOutOfIterationsSaysSo) {
  const auto dir = scratch_dir("warn_budget");
  std::string scene = room("", lamp("[1, 1, 1]"));
  scene.insert(scene.size() - 1, R"(, "solver": {"max_iterations": 1})");
  write_file(dir / "scene.json", scene);
  const auto r = run_imrad(
      "solve '" + (dir / "scene.json").string() + "' -o '" + (dir / "out").string() + "' --quiet",
      dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("stopped at its iteration budget (max_iterations 1)"), std::string::npos)
      << r.err;
  EXPECT_NE(read_file(dir / "out" / "result.vtm").find("VTKFile"), std::string::npos);
  EXPECT_NE(read_file(dir / "out" / "stats.json").find("\"max_iterations\""), std::string::npos);
}

}  // namespace
}  // namespace imrad
