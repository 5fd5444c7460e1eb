// `imrad render` end to end: the EXR it writes (size, channels, the same values as the
// in-process render), the false-colour PNG (a picture, not blank, and a legend), culling on by
// default, and bad input exiting 2 with one line. No X display needed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "io/vtk/exr_writer.hpp"
#include "tests/viz/render_scene.hpp"
#include "tests/viz/viz_test_support.hpp"
#include "viz/render/false_colour.hpp"
#include "viz/render/luminance_image.hpp"
#include "viz/render/pinhole_camera.hpp"
#include "viz/render/render_surfaces.hpp"

namespace imrad {
namespace {

// `imrad render ARGS`, run in `dir`.
viz_test::RunResult render(const std::string& args, const std::filesystem::path& dir) {
  return viz_test::run_imrad("render " + args, dir);
}

class RenderCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new viz_test::ScratchDir("render-command");
    const render_test::SolvedScene solved = render_test::solve_box_with_table();
    render_test::write_result(*solved.state, out_dir());
  }
  static void TearDownTestSuite() {
    // IMRAD_RENDER_TEST_KEEP=DIR keeps the pictures to look at.
    if (const char* keep = std::getenv("IMRAD_RENDER_TEST_KEEP"); keep != nullptr && *keep) {
      std::filesystem::create_directories(keep);
      std::filesystem::copy(dir_->path(), keep,
                            std::filesystem::copy_options::recursive |
                                std::filesystem::copy_options::overwrite_existing);
    }
    delete dir_;
  }
  static std::filesystem::path out_dir() { return dir_->path() / "out"; }
  static std::filesystem::path scratch() { return dir_->path(); }
  static std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }
  static viz_test::ScratchDir* dir_;
};
viz_test::ScratchDir* RenderCommand::dir_ = nullptr;

const std::vector<float>* channel(const ExrImage& image, const std::string& name) {
  for (const auto& [n, values] : image.channels)
    if (n == name) return &values;
  return nullptr;
}

TEST_F(RenderCommand, WritesReadableExrOfTheRequestedSize) {
  const auto exr = scratch() / "picture.exr";
  const auto r =
      render(quoted(out_dir()) + " -o " + quoted(exr) + " --size 200x120 --quiet", scratch());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const ExrImage image = read_exr_channels(exr);
  EXPECT_EQ(image.width, 200);
  EXPECT_EQ(image.height, 120);
  for (const char* name : {"L_cd_m2", "R", "G", "B"}) {
    const std::vector<float>* values = channel(image, name);
    ASSERT_NE(values, nullptr) << name;
    ASSERT_EQ(values->size(), 200u * 120u) << name;
  }
  // The same picture as rendered in process, value for value.
  const RenderInput input = load_render_input(out_dir() / "result.vtm", std::nullopt);
  const PinholeCamera camera(place_camera(CameraSpec{}, input.surfaces.bounds, 200.0 / 120.0), 200,
                             120);
  const LuminanceImage expected = render_luminance(input.surfaces, camera, RenderSettings{});
  const std::vector<float>& luminance = *channel(image, "L_cd_m2");
  std::size_t lit = 0;
  for (std::size_t i = 0; i < luminance.size(); ++i) {
    ASSERT_EQ(luminance[i], expected.values[i]) << "pixel " << i;
    ASSERT_TRUE(std::isfinite(luminance[i]) && luminance[i] >= 0.0f);
    lit += luminance[i] > 0.0f ? 1 : 0;
    ASSERT_EQ((*channel(image, "G"))[i], luminance[i]);
  }
  EXPECT_GT(lit, luminance.size() / 4);  // the fit preset: the room fills about a third
}

TEST_F(RenderCommand, CullsBackFacesByDefault) {
  const auto exr = scratch() / "culled.exr";
  const auto culled =
      render(quoted(out_dir()) + " -o " + quoted(exr) + " --size 160x100", scratch());
  ASSERT_EQ(culled.status, 0) << culled.err;
  EXPECT_NE(culled.out.find("back faces 0.0 %"), std::string::npos) << culled.out;
  const auto plain = render(
      quoted(out_dir()) + " -o " + quoted(exr) + " --size 160x100 --no-cull-back-faces", scratch());
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(plain.out.find("back faces 0.0 %"), std::string::npos) << plain.out;
  const ExrImage image = read_exr_channels(exr);
  const std::vector<float>& values = *channel(image, "L_cd_m2");
  const auto black = std::count(values.begin(), values.end(), 0.0f);
  EXPECT_GT(black, static_cast<long>(values.size() * 9 / 10));  // the near walls' backs, and around
}

TEST_F(RenderCommand, FalseColourPngHasPictureAndLegend) {
  const auto exr = scratch() / "fc.exr";
  const auto png = scratch() / "fc.png";
  const auto r = render(
      quoted(out_dir()) + " -o " + quoted(exr) + " --size 320x200 --false-colour " + quoted(png),
      scratch());
  ASSERT_EQ(r.status, 0) << r.err;
  const viz_test::Image image = viz_test::read_png(png);
  ASSERT_GT(image.width, 320);  // the legend is right of the picture
  ASSERT_GE(image.height, 200);
  const int top = image.height - 200;  // read_png's row 0 is the bottom
  std::set<viz_test::Rgb> colours;
  std::size_t no_value = 0;
  for (int y = top; y < image.height; ++y)
    for (int x = 0; x < 320; ++x) {
      const viz_test::Rgb& c = image.at(x, y);
      colours.insert(c);
      no_value += c == viz_test::Rgb{0, 0, 0} ? 1 : 0;
    }
  EXPECT_GT(colours.size(), 40u) << "a picture, not a flat fill";
  EXPECT_GT(no_value, 320u * 200u / 4u) << "around the room";
  EXPECT_LT(no_value, 320u * 200u * 4u / 5u) << "the room fills about a third";
  // The legend: a colour bar holding both ends of the scale, and dark text.
  const ExrImage picture = read_exr_channels(exr);
  LuminanceImage li;
  li.width = picture.width;
  li.height = picture.height;
  li.values = *channel(picture, "L_cd_m2");
  li.kinds.assign(li.values.size(), PixelKind::surface);
  for (std::size_t i = 0; i < li.values.size(); ++i)
    if (li.values[i] == 0.0f) li.kinds[i] = PixelKind::miss;
  const ColorRange range = false_colour_range(li, false);
  const auto to_rgb = [](const std::array<unsigned char, 3>& c) {
    return viz_test::Rgb{c[0], c[1], c[2]};
  };
  const viz_test::Rgb low = to_rgb(false_colour(range.lo, range, false));
  const viz_test::Rgb high = to_rgb(false_colour(range.hi, range, false));
  bool has_low = false, has_high = false;
  std::size_t dark = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 320; x < image.width; ++x) {
      const viz_test::Rgb& c = image.at(x, y);
      has_low = has_low || viz_test::near(c, low, 2);
      has_high = has_high || viz_test::near(c, high, 2);
      dark += c[0] + c[1] + c[2] < 150 ? 1 : 0;
    }
  EXPECT_TRUE(has_low);
  EXPECT_TRUE(has_high);
  EXPECT_GT(dark, 200u) << "legend text and frame";
}

TEST_F(RenderCommand, TheScaleFollowsThePictureUnlessAsked) {
  const auto exr = scratch() / "scale.exr";
  const auto png = scratch() / "scale.png";
  const auto scale_of = [&](const std::string& extra) {
    const auto r = render(quoted(out_dir()) + " -o " + quoted(exr) + " --size 160x100 " +
                              "--array E_total --false-colour " + quoted(png) + extra,
                          scratch());
    EXPECT_EQ(r.status, 0) << r.err;
    const auto at = r.out.find(png.string() + " (");
    return at == std::string::npos ? std::string() : r.out.substr(at + png.string().size() + 2, 3);
  };
  // The occluder: the plate's top at 1000 lux is 6× the floor's median lit value: linear.
  EXPECT_EQ(scale_of(""), "lin");
  EXPECT_EQ(scale_of(" --log"), "log");
  EXPECT_EQ(scale_of(" --range 10,500 --log"), "log");
  EXPECT_EQ(scale_of(" --range 0,1000"), "lin");
  EXPECT_EQ(scale_of(" --linear"), "lin");
  const auto both = render(quoted(out_dir()) + " -o " + quoted(exr) + " --log --linear", scratch());
  EXPECT_EQ(both.status, 2);
}

struct BadCase {
  const char* name;
  std::string args;  // after the output folder; "{dir}" is the scratch folder
};

TEST_F(RenderCommand, BadInputExitsTwoWithOneLine) {
  const std::string exr = quoted(scratch() / "bad.exr");
  const std::string folder = quoted(out_dir());
  const std::vector<BadCase> cases = {
      {"missing folder", quoted(scratch() / "nowhere") + " -o " + exr},
      {"unknown array", folder + " -o " + exr + " --array E_nosuch"},
      {"tiny size", folder + " -o " + exr + " --size 8x8"},
      {"size not WxH", folder + " -o " + exr + " --size big"},
      {"range reversed", folder + " -o " + exr + " --range 5,1"},
      {"log range from 0", folder + " -o " + exr + " --log --range 0,10"},
      {"camera", folder + " -o " + exr + " --camera sideways"},
      {"not exr", folder + " -o " + quoted(scratch() / "bad.png")},
      {"false colour not png", folder + " -o " + exr + " --false-colour x.jpg"},
      {"step without solve.pvd", folder + " -o " + exr + " --step 3"},
      {"scene json", quoted(std::filesystem::path(IMRAD_SOURCE_DIR) / "data/scenes/occluder.json") +
                         " -o " + exr},
      {"no -o", folder},
  };
  for (const BadCase& c : cases) {
    const auto r = render(c.args, scratch());
    EXPECT_EQ(r.status, 2) << c.name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("imrad", 0), 0u) << c.name << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(scratch() / "bad.exr")) << c.name;
  }
}

}  // namespace
}  // namespace imrad
