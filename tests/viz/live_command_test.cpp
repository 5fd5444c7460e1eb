// imrad view --live on the command line: what it accepts, and a screenshot of the live state.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/viz/viz_test_support.hpp"

namespace imrad::viz {
namespace {

using viz_test::RunResult;
using viz_test::ScratchDir;

// 'PATH' for the shell (appended piecewise: GCC 12's -Wrestrict misfires on "'" + s + "'").
std::string quoted(const std::filesystem::path& path) {
  std::string out(1, '\'');
  out.append(path.string());
  out.push_back('\'');
  return out;
}

std::string occluder() {
  return quoted(std::filesystem::path(IMRAD_SOURCE_DIR) / "data/scenes/occluder.json");
}

TEST(LiveCommand, NeedsASceneFile) {
  ScratchDir dir("live-cmd");
  const RunResult r = viz_test::run_imrad("view " + quoted(dir.path()) + " --live", dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--live"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("SCENE.json"), std::string::npos) << r.err;
}

TEST(LiveCommand, RefusesAStep) {
  IMRAD_REQUIRE_DISPLAY();
  ScratchDir dir("live-cmd");
  const RunResult r = viz_test::run_imrad("view " + occluder() + " --live --step 0", dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--step"), std::string::npos) << r.err;
}

TEST(LiveCommand, ScreenshotOfTheLiveStateListsTheControls) {
  IMRAD_REQUIRE_DISPLAY();
  ScratchDir dir("live-cmd");
  const auto png = dir.path() / "live.png";
  const RunResult r = viz_test::run_imrad(
      "view " + occluder() + " --live --size 240x160 --screenshot " + quoted(png), dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("live controls: reflectance of floor 0.50"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("dimming of bulb 100 %"), std::string::npos) << r.out;
  const viz_test::Image image = viz_test::read_png(png);
  EXPECT_EQ(image.width, 240);
  EXPECT_EQ(image.height, 160);
}

}  // namespace
}  // namespace imrad::viz
