// `imrad render`'s picture against the solution: at each pixel centre the ray's first front
// face (found by brute force, without Embree) and the luminance ρE/π the solver's meshes give
// there must be what the rendered pixel holds. No X display needed (Embree only).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "tests/viz/render_scene.hpp"
#include "tests/viz/viz_test_support.hpp"
#include "viz/render/luminance_image.hpp"
#include "viz/render/pinhole_camera.hpp"
#include "viz/render/render_surfaces.hpp"

namespace imrad {
namespace {

struct Comparison {
  std::size_t compared = 0, near_edges = 0, kind_mismatches = 0, near_leaf_edges = 0;
  double max_relative_error = 0.0;
  int worst_surface = -1;  // where the largest error is
  Vec3 worst_point = Vec3::Zero();
  double worst_rendered = 0.0, worst_reference = 0.0;
};

Comparison compare_with_solution(const render_test::SolvedScene& solved,
                                 const LuminanceImage& image, const PinholeCamera& camera) {
  Comparison c;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const auto pixel = static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                         static_cast<std::size_t>(x);
      const auto hit = render_test::first_front_hit(solved.scene, camera.eye(),
                                                    camera.pixel_centre_direction(x, y));
      // Rays grazing an edge may meet the neighbour in float: those are left out (counted).
      if (hit && hit->edge_distance_m < 1e-4) {
        ++c.near_edges;
        continue;
      }
      const PixelKind expected = hit ? PixelKind::surface : PixelKind::miss;
      if (image.kinds[pixel] != expected) {
        ++c.kind_mismatches;
        continue;
      }
      if (!hit) continue;
      if (render_test::leaf_edge_distance_m(*solved.state, hit->surface, hit->point) < 1e-6) {
        ++c.near_leaf_edges;
        continue;
      }
      const double reference =
          render_test::solution_luminance_cd_m2(*solved.state, hit->surface, hit->point);
      const double rendered = static_cast<double>(image.values[pixel]);
      if (const double e = std::abs(rendered - reference) / reference; e > c.max_relative_error) {
        c = Comparison{c.compared,   c.near_edges, c.kind_mismatches, c.near_leaf_edges, e,
                       hit->surface, hit->point,   rendered,          reference};
      }
      ++c.compared;
    }
  }
  return c;
}

class RenderLuminance : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    solved_ = new render_test::SolvedScene(render_test::solve_box_with_table());
    dir_ = new viz_test::ScratchDir("render-luminance");
    render_test::write_result(*solved_->state, dir_->path());
    input_ = new RenderInput(load_render_input(dir_->path() / "result.vtm", std::nullopt));
  }
  static void TearDownTestSuite() {
    delete input_;
    delete dir_;
    delete solved_;
  }
  static render_test::SolvedScene* solved_;
  static viz_test::ScratchDir* dir_;
  static RenderInput* input_;
};
render_test::SolvedScene* RenderLuminance::solved_ = nullptr;
viz_test::ScratchDir* RenderLuminance::dir_ = nullptr;
RenderInput* RenderLuminance::input_ = nullptr;

TEST_F(RenderLuminance, DefaultArrayIsLuminance) {
  EXPECT_EQ(input_->array.name, "L_cd_m2");
  EXPECT_EQ(input_->degenerate_cells, 0u);
  EXPECT_EQ(input_->cells_without_array, 0u);
}

// From the default `fit` camera (outside the room) every ray passes through the near walls'
// backs: with culling, the default, the picture is the room's inside and matches the solution.
TEST_F(RenderLuminance, FitCameraMatchesSolutionAtPixelCentres) {
  const int width = 240, height = 150;
  const CameraPose pose = place_camera(CameraSpec{}, input_->surfaces.bounds, 1.6);
  const PinholeCamera camera(pose, width, height);
  const LuminanceImage image = render_luminance(input_->surfaces, camera, RenderSettings{});
  ASSERT_EQ(image.width, width);
  ASSERT_EQ(image.height, height);
  EXPECT_EQ(image.count(PixelKind::back_face), 0u);
  // The fit preset frames the bounds' corners with a margin: the room fills about a third.
  EXPECT_GT(image.count(PixelKind::surface), image.values.size() / 4);

  const Comparison c = compare_with_solution(*solved_, image, camera);
  RecordProperty("max_relative_error", std::to_string(c.max_relative_error));
  std::printf(
      "fit: %zu pixels compared, %zu near edges, %zu near leaf edges, %zu kind mismatches, "
      "max rel err %.3g\n",
      c.compared, c.near_edges, c.near_leaf_edges, c.kind_mismatches, c.max_relative_error);
  EXPECT_LT(c.near_leaf_edges, image.values.size() / 50);
  EXPECT_GT(c.compared, image.values.size() / 4);
  EXPECT_LT(c.near_edges, image.values.size() / 50);
  EXPECT_EQ(c.kind_mismatches, 0u);
  EXPECT_LT(c.max_relative_error, 1e-6);  // float pixels: 6e-8 measured
}

// From inside the room, looking at the table and the floor under it (a shadow).
TEST_F(RenderLuminance, InsideCameraMatchesSolutionAtPixelCentres) {
  CameraSpec spec;
  spec.preset = CameraPreset::custom;
  spec.position = Vec3(2.8, 1.9, 2.2);
  spec.target = Vec3(1.2, 0.7, 0.3);
  spec.fov_deg = 60.0;
  const CameraPose pose = place_camera(spec, input_->surfaces.bounds, 1.6);
  const PinholeCamera camera(pose, 200, 125);
  const LuminanceImage image = render_luminance(input_->surfaces, camera, RenderSettings{});
  EXPECT_EQ(image.count(PixelKind::miss), 0u);  // a closed room
  const Comparison c = compare_with_solution(*solved_, image, camera);
  std::printf(
      "inside: %zu pixels compared, %zu near edges, %zu near leaf edges, %zu kind "
      "mismatches, max rel err %.3g (surface %d at %.4f %.4f %.4f: %.6g rendered, %.6g "
      "solution)\n",
      c.compared, c.near_edges, c.near_leaf_edges, c.kind_mismatches, c.max_relative_error,
      c.worst_surface, c.worst_point.x(), c.worst_point.y(), c.worst_point.z(), c.worst_rendered,
      c.worst_reference);
  EXPECT_GT(c.compared, image.values.size() * 9 / 10);
  EXPECT_LT(c.near_leaf_edges, image.values.size() / 50);
  EXPECT_EQ(c.kind_mismatches, 0u);
  EXPECT_LT(c.max_relative_error, 1e-6);  // float pixels: 6e-8 measured
}

// Without culling the `fit` camera sees the backs of the near walls: black back-face pixels.
TEST_F(RenderLuminance, WithoutCullingOutsideCameraSeesBackFaces) {
  const CameraPose pose = place_camera(CameraSpec{}, input_->surfaces.bounds, 1.6);
  const PinholeCamera camera(pose, 160, 100);
  RenderSettings settings;
  settings.cull_back_faces = false;
  const LuminanceImage image = render_luminance(input_->surfaces, camera, settings);
  EXPECT_GT(image.count(PixelKind::back_face), image.values.size() / 4);
  EXPECT_LT(image.count(PixelKind::surface), image.values.size() / 100);  // edges only
  for (std::size_t i = 0; i < image.values.size(); ++i) {
    if (image.kinds[i] == PixelKind::back_face) {
      ASSERT_EQ(image.values[i], 0.0f);
    }
  }
}

}  // namespace
}  // namespace imrad
