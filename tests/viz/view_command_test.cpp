// `imrad view` end to end: exit codes for bad input, and off-screen screenshots read back as
// pixels. Screenshots need an X display here (Debian's VTK renders through X even off screen):
// scripts/test runs the suite under xvfb-run; without DISPLAY those tests skip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <string>

#include "tests/viz/box_result.hpp"
#include "tests/viz/viz_test_support.hpp"
#include "viz/base/colour_map.hpp"

namespace imrad {
namespace {

namespace fs = std::filesystem;
using viz_test::Image;
using viz_test::Rgb;
using viz_test::RunResult;
using viz_test::ScratchDir;

const Rgb kWhite{255, 255, 255};
// The lowest and highest colours of the scale (viz/base/colour_map.hpp).
Rgb scale_colour(double t) {
  const auto rgb = perceptual_colour(t);
  return Rgb{static_cast<int>(std::lround(255 * rgb[0])),
             static_cast<int>(std::lround(255 * rgb[1])),
             static_cast<int>(std::lround(255 * rgb[2]))};
}
const Rgb kLowest = scale_colour(0.0);
const Rgb kHighest = scale_colour(1.0);

// Pixels of the 3D view that are not background: the legend strip on the right is left out.
std::vector<Rgb> scene_pixels(const Image& image) {
  std::vector<Rgb> pixels;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width * 6 / 10; ++x) {
      if (!viz_test::near(image.at(x, y), kWhite, 6)) pixels.push_back(image.at(x, y));
    }
  }
  return pixels;
}

double fraction_near(const std::vector<Rgb>& pixels, const Rgb& colour) {
  std::size_t n = 0;
  for (const Rgb& p : pixels) n += viz_test::near(p, colour, 12) ? 1 : 0;
  return pixels.empty() ? 0.0 : static_cast<double>(n) / static_cast<double>(pixels.size());
}

std::size_t distinct_colours(const Image& image) {
  std::set<Rgb> colours(image.pixels.begin(), image.pixels.end());
  return colours.size();
}

class ViewCommand : public testing::Test {
 protected:
  // One solved output shared by the suite: the occluder scene (a point source above a square
  // occluder over a floor) solves in well under a second.
  static void SetUpTestSuite() {
    solved_ = new ScratchDir("solved");
    const RunResult r = viz_test::run_imrad("solve '" + std::string(IMRAD_SOURCE_DIR) +
                                                "/data/scenes/occluder.json' -o '" +
                                                (solved_->path() / "out").string() + "' --quiet",
                                            solved_->path());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete solved_;
    solved_ = nullptr;
  }
  static fs::path out() { return solved_->path() / "out"; }

  ScratchDir dir_{"view"};
  static ScratchDir* solved_;
};
ScratchDir* ViewCommand::solved_ = nullptr;

TEST_F(ViewCommand, UnknownArrayExits2NamingItAndTheAvailableOnes) {
  const RunResult r =
      viz_test::run_imrad("view '" + out().string() + "' --array E_nope", dir_.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("E_nope"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("available: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("E_total"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("depth"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
}

TEST_F(ViewCommand, UnknownLayerExits2) {
  const RunResult r = viz_test::run_imrad("view '" + out().string() + "' --layer sky", dir_.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--layer sky"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bulb"), std::string::npos) << r.err;  // the lit layer is listed
}

// imrad view SCENE.json solves the scene into a temporary folder (progress on stderr), shows
// it, and removes the folder.
TEST_F(ViewCommand, SceneFileIsSolvedFirstThenShown) {
  IMRAD_REQUIRE_DISPLAY();
  const fs::path png = dir_.path() / "scene.png";
  const RunResult r = viz_test::run_imrad("view '" + std::string(IMRAD_SOURCE_DIR) +
                                              "/data/scenes/occluder.json' --screenshot '" +
                                              png.string() + "' --size 320x200",
                                          dir_.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const Image image = viz_test::read_png(png);
  EXPECT_EQ(image.width, 320);
  EXPECT_GT(distinct_colours(image), 20U);
  // "imrad view: solving SCENE into FOLDER (removed ...)", then the solver's progress.
  const std::string into = " into ";
  const std::size_t at = r.err.find(into);
  ASSERT_EQ(r.err.rfind("imrad view: solving ", 0), 0u) << r.err;
  ASSERT_NE(at, std::string::npos) << r.err;
  const std::string folder =
      r.err.substr(at + into.size(), r.err.find(' ', at + into.size()) - at - into.size());
  EXPECT_NE(r.err.find("iteration"), std::string::npos) << "progress: " << r.err;
  EXPECT_NE(r.out.find("result.vtm"), std::string::npos) << r.out;
  EXPECT_FALSE(folder.empty());
  EXPECT_FALSE(fs::exists(folder)) << folder << " left behind";
}

TEST_F(ViewCommand, MissingOrBadSceneFileExits2WithOneLine) {
  const fs::path bad = dir_.path() / "bad.json";
  std::ofstream(bad) << "{ \"name\": ";
  for (const std::string& scene : {(dir_.path() / "missing.json").string(), bad.string()}) {
    const RunResult r = viz_test::run_imrad(
        "view '" + scene + "' --screenshot '" + (dir_.path() / "x.png").string() + "'",
        dir_.path());
    if (!viz_test::has_display() && r.status == 1) continue;  // the display is checked first
    EXPECT_EQ(r.status, 2) << scene << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), scene == bad.string() ? 2 : 1)
        << "the solving line, then one error line: " << r.err;
    EXPECT_FALSE(fs::exists(dir_.path() / "x.png"));
  }
}

TEST_F(ViewCommand, BadOptionsExit2) {
  const std::string base =
      "view '" + out().string() + "' --screenshot '" + (dir_.path() / "x.png").string() + "'";
  for (const std::string& bad :
       {std::string(" --size 100"), std::string(" --size 0x100"), std::string(" --camera side"),
        std::string(" --step 7"), std::string(" --camera pos=1,1,1")}) {
    const RunResult r = viz_test::run_imrad(base + bad, dir_.path());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_.path() / "x.png")) << bad;
  }
}

TEST_F(ViewCommand, WithoutADisplayItSaysToUseXvfb) {
  const fs::path png = dir_.path() / "shot.png";
  const RunResult r =
      viz_test::run_imrad("view '" + out().string() + "' --screenshot '" + png.string() + "'",
                          dir_.path(), "env -u DISPLAY");
  if (r.status == 0) {  // a VTK that renders without X (EGL, OSMesa) needs no display
    EXPECT_TRUE(fs::exists(png));
    return;
  }
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
}

TEST_F(ViewCommand, ScreenshotOfASolvedSceneHasTheSizeAndShowsTheScene) {
  IMRAD_REQUIRE_DISPLAY();
  const fs::path png = dir_.path() / "occluder.png";
  const RunResult r = viz_test::run_imrad(
      "view '" + out().string() + "' --screenshot '" + png.string() + "' --size 640x400",
      dir_.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const Image image = viz_test::read_png(png);
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 400);
  // The floor's falloff, the shadow and the lit occluder give many colours; the surfaces
  // cover a good part of the view (the fit preset frames the bounds).
  EXPECT_GT(distinct_colours(image), 50U);
  const std::vector<Rgb> scene = scene_pixels(image);
  EXPECT_GT(static_cast<double>(scene.size()), 0.2 * 640 * 400 * 0.6);
  EXPECT_GT(fraction_near(scene, kLowest), 0.05);  // the umbra: 0 lux, the lowest colour
}

TEST_F(ViewCommand, WireframeDrawsMeshLinesInTheirOwnHue) {
  IMRAD_REQUIRE_DISPLAY();
  const auto dark_count = [&](const std::string& extra) {
    const fs::path png = dir_.path() / "wire.png";
    const RunResult r = viz_test::run_imrad("view '" + out().string() + "' --layer bulb " +
                                                "--camera top --size 600x400 --screenshot '" +
                                                png.string() + "'" + extra,
                                            dir_.path());
    EXPECT_EQ(r.status, 0) << r.err;
    if (!extra.empty()) {
      EXPECT_NE(r.out.find("lines: interaction mesh of bulb"), std::string::npos) << r.out;
    }
    std::size_t cyan = 0;
    for (const Rgb& p : scene_pixels(viz_test::read_png(png))) {
      // The lines' cyan: the colour map's blue channel never exceeds 140, and where it is
      // highest its red is 252; blends of two of its colours stay within that.
      cyan += p[2] > 160 && p[0] < 90 ? 1 : 0;
    }
    return cyan;
  };
  const std::size_t plain = dark_count("");
  const std::size_t wire = dark_count(" --wireframe");
  EXPECT_LT(plain, 50U);  // the false colours have no cyan
  EXPECT_GT(wire, 2000U) << "mesh lines drawn";
}

TEST_F(ViewCommand, StepShowsATimeStepOfSolvePvd) {
  IMRAD_REQUIRE_DISPLAY();
  const fs::path png = dir_.path() / "step.png";
  const RunResult r = viz_test::run_imrad(
      "view '" + out().string() + "' --step 0 --size 200x100 --screenshot '" + png.string() + "'",
      dir_.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(".vtm (step 0)"), std::string::npos) << r.out;
  EXPECT_EQ(viz_test::read_png(png).width, 200);
}

class ViewColours : public testing::Test {
 protected:
  void SetUp() override { viz_test::write_two_sided_box(dir_.path()); }
  // Renders the box and returns the 3D view's non-background pixels.
  std::vector<Rgb> render(const std::string& options, RunResult* run = nullptr) {
    const fs::path png = dir_.path() / "box.png";
    fs::remove(png);
    const RunResult r =
        viz_test::run_imrad("view '" + dir_.path().string() + "' " + options +
                                " --size 500x300 --screenshot '" + png.string() + "'",
                            dir_.path());
    EXPECT_EQ(r.status, 0) << r.err;
    if (run != nullptr) *run = r;
    return scene_pixels(viz_test::read_png(png));
  }
  ScratchDir dir_{"box"};
};

TEST_F(ViewColours, LayerColoursByThatLayersArrayWithBackFacesCulled) {
  IMRAD_REQUIRE_DISPLAY();
  // From above, the ceiling shows its back and is culled: only the floor's E_a (100 = the
  // bottom of the scale) is seen. 5 % of pixels are allowed for anti-aliased edges.
  RunResult run;
  const std::vector<Rgb> from_above = render("--layer a --camera top", &run);
  EXPECT_NE(run.out.find("E_a [lux], linear 100 .. 300"), std::string::npos) << run.out;
  ASSERT_GT(from_above.size(), 10000U);
  EXPECT_GT(fraction_near(from_above, kLowest), 0.95);
  // From below, the floor is culled and the ceiling's 300 lux (the top of the scale) shows.
  const std::vector<Rgb> from_below =
      render("--layer a --camera pos=0.5,0.5,-4:target=0.5,0.5,0.5:up=0,1,0");
  ASSERT_GT(from_below.size(), 10000U);
  EXPECT_GT(fraction_near(from_below, kHighest), 0.95);
}

TEST_F(ViewColours, LayerIsTheSameAsAskingForItsArray) {
  IMRAD_REQUIRE_DISPLAY();
  const std::vector<Rgb> by_layer = render("--layer b --camera top");
  const std::vector<Rgb> by_array = render("--array E_b --camera top");
  EXPECT_EQ(by_layer, by_array);
  // E_b ramps over the whole scale across the floor: both ends and much between.
  EXPECT_GT(fraction_near(by_layer, kLowest), 0.02);
  EXPECT_GT(fraction_near(by_layer, kHighest), 0.02);
  EXPECT_GT(std::set<Rgb>(by_layer.begin(), by_layer.end()).size(), 100U);
  // Another layer gives another picture (E_a is one colour on the floor).
  const std::vector<Rgb> other = render("--layer a --camera top");
  EXPECT_NE(by_layer, other);
}

}  // namespace
}  // namespace imrad
