// imrad view --live, the VTK side: the live keys without a window, the swap of a new result
// into the scene, and off-screen screenshots before and after a reflectance change.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "solver/results/results_builder.hpp"
#include "tests/viz/render_scene.hpp"
#include "tests/viz/viz_test_support.hpp"
#include "viz/base/array_choice.hpp"
#include "viz/base/live_session.hpp"
#include "viz/internal/live_controls.hpp"
#include "viz/internal/screenshot.hpp"
#include "viz/internal/view_scene.hpp"

namespace imrad::viz {
namespace {

using viz_test::ScratchDir;

int find_control(const LiveSession& session, LiveControlKind kind, const std::string& layer) {
  const std::vector<LiveControl>& controls = session.controls();
  for (std::size_t i = 0; i < controls.size(); ++i)
    if (controls[i].kind == kind && controls[i].layer == layer) return static_cast<int>(i);
  return -1;
}

// A solved box with a table in a live session, its first result in a ViewScene.
class LiveView : public ::testing::Test {
 protected:
  void SetUp() override {
    render_test::SolvedScene solved = render_test::solve_box_with_table();
    session_ = std::make_unique<LiveSession>(std::move(solved.state), ShootingOptions{});
    const std::optional<MultiBlockResult> first = session_->take_result(generation_);
    ASSERT_TRUE(first.has_value());
    file_ = std::make_unique<MultiblockFile>(live_multiblock(*first, dir_.path() / "first.vtm"));
    SceneSettings settings;
    settings.color = ColorArray{"E_total", ArrayAssociation::point};
    scene_ = std::make_unique<ViewScene>(*file_, block_meshes(*file_), settings);
    live_ = std::make_unique<LiveControls>(*session_, *scene_, file_, generation_, dir_.path());
  }

  ScratchDir dir_{"live"};
  std::uint64_t generation_ = 0;
  std::unique_ptr<LiveSession> session_;
  std::unique_ptr<MultiblockFile> file_;
  std::unique_ptr<ViewScene> scene_;
  std::unique_ptr<LiveControls> live_;
};

TEST_F(LiveView, TheVtkBlocksHoldTheResultsValuesExactly) {
  render_test::SolvedScene solved = render_test::solve_box_with_table();
  const MultiBlockResult result = build_result(*solved.state);
  const MultiblockFile file = live_multiblock(result, dir_.path() / "check.vtm");
  ASSERT_EQ(file.blocks.size(), result.blocks.size());
  for (std::size_t b = 0; b < result.blocks.size(); ++b) {
    const PolygonMeshBlock& block = result.blocks[b];
    EXPECT_EQ(file.blocks[b].name, block.name);
    for (const NamedArray& array : block.point_arrays) {
      vtkDataArray* vtk = find_array(file.blocks[b].data, {array.name, ArrayAssociation::point});
      ASSERT_NE(vtk, nullptr) << array.name;
      for (std::size_t i = 0; i < array.values.size(); ++i)
        ASSERT_EQ(vtk->GetTuple1(static_cast<vtkIdType>(i)), array.values[i]) << array.name;
    }
  }
}

TEST_F(LiveView, KeysChooseAControlAndStepIt) {
  const int box = find_control(*session_, LiveControlKind::reflectance, "box");
  ASSERT_GE(box, 0);
  while (live_->current() != box) ASSERT_TRUE(live_->press(']'));
  EXPECT_NE(live_->overlay_text().find("reflectance of box: 0.50"), std::string::npos)
      << live_->overlay_text();
  session_->set_hold(true);
  EXPECT_TRUE(live_->press('-'));
  EXPECT_TRUE(live_->press('-'));
  EXPECT_DOUBLE_EQ(session_->value(box), 0.4);
  EXPECT_TRUE(live_->press('+'));
  EXPECT_DOUBLE_EQ(session_->value(box), 0.45);
  EXPECT_TRUE(live_->press('0'));
  EXPECT_DOUBLE_EQ(session_->value(box), 0.5);
  EXPECT_FALSE(live_->press('x'));
  const int count = static_cast<int>(session_->controls().size());
  live_->press('[');
  EXPECT_EQ(live_->current(), (box + count - 1) % count);
  session_->set_hold(false);
  ASSERT_TRUE(session_->wait_idle(300.0));
  EXPECT_TRUE(session_->applied().empty());  // back at 0.5 before anything ran
}

// Pixel statistics of a screenshot: share of non-background pixels and the mean colour.
struct Stats {
  double coloured = 0.0;
  double mean[3] = {0.0, 0.0, 0.0};
  int distinct = 0;
};

Stats stats(const viz_test::Image& image) {
  Stats s;
  std::set<int> colours;
  for (const viz_test::Rgb& p : image.pixels) {
    if (!viz_test::near(p, {255, 255, 255}, 3)) s.coloured += 1.0;
    for (std::size_t c = 0; c < 3; ++c) s.mean[c] += p[c];
    colours.insert((p[0] << 16) | (p[1] << 8) | p[2]);
  }
  const double n = std::max<double>(1.0, static_cast<double>(image.pixels.size()));
  s.coloured /= n;
  for (double& m : s.mean) m /= n;
  s.distinct = static_cast<int>(colours.size());
  return s;
}

TEST_F(LiveView, ScreenshotChangesAfterAReflectanceChange) {
  IMRAD_REQUIRE_DISPLAY();
  const CameraSpec camera;
  write_screenshot(*scene_, camera, 400, 260, dir_.path() / "before.png");
  const int box = find_control(*session_, LiveControlKind::reflectance, "box");
  session_->request(box, 0.9);
  ASSERT_TRUE(session_->wait_idle(300.0));
  ASSERT_TRUE(live_->poll());  // the new result is swapped in
  EXPECT_EQ(live_->generation(), 2u);
  write_screenshot(*scene_, camera, 400, 260, dir_.path() / "after.png");

  const viz_test::Image before = viz_test::read_png(dir_.path() / "before.png");
  const viz_test::Image after = viz_test::read_png(dir_.path() / "after.png");
  ASSERT_EQ(before.width, 400);
  ASSERT_EQ(after.width, 400);
  ASSERT_EQ(before.pixels.size(), after.pixels.size());
  const Stats a = stats(before), b = stats(after);
  EXPECT_GT(a.coloured, 0.3) << "blank before";
  EXPECT_GT(b.coloured, 0.3) << "blank after";
  EXPECT_GT(b.distinct, 50);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < before.pixels.size(); ++i)
    if (!viz_test::near(before.pixels[i], after.pixels[i], 10)) ++changed;
  const double share = static_cast<double>(changed) / static_cast<double>(before.pixels.size());
  double mean_shift = 0.0;
  for (std::size_t c = 0; c < 3; ++c) mean_shift += std::abs(a.mean[c] - b.mean[c]);
  EXPECT_GT(share, 0.05) << "mean shift " << mean_shift;
  EXPECT_GT(mean_shift, 2.0) << "changed share " << share;
}

}  // namespace
}  // namespace imrad::viz
