#include "io/vtk/exr_writer.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/io/temp_dir.hpp"

namespace imrad {
namespace {

TEST(ExrWriter, TwoFloatChannelsRoundTripExactly) {
  test::TempDir dir;
  // 3 x 2, x fastest; values that half floats could not hold, so FLOAT storage is checked.
  const std::vector<float> total = {1.0f, 2.5f, 12345.678f, 1e-6f, 0.0f, 99999.5f};
  const std::vector<float> downlights = {0.5f, 1.25f, 6000.125f, 3e-7f, -0.0f, 7.0f};
  const auto path = dir.path() / "grids" / "workplane.exr";
  write_exr(path, 3, 2, {{"E_total", total}, {"E_downlights", downlights}});
  EXPECT_EQ(test::list_dir(path.parent_path()), std::vector<std::string>{"workplane.exr"});

  const ExrImage image = read_exr_channels(path);
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  ASSERT_EQ(image.channels.size(), 2u);
  // OpenEXR stores channels sorted by name.
  EXPECT_EQ(image.channels[0].first, "E_downlights");
  EXPECT_EQ(image.channels[1].first, "E_total");
  EXPECT_EQ(image.channels[0].second, downlights);  // ZIP is lossless: exact equality
  EXPECT_EQ(image.channels[1].second, total);
}

TEST(ExrWriter, OverwriteReplacesTheImage) {
  test::TempDir dir;
  const auto path = dir.path() / "g.exr";
  write_exr(path, 2, 1, {{"E_total", {1.0f, 2.0f}}});
  write_exr(path, 1, 3, {{"E_sky", {4.0f, 5.0f, 6.0f}}});
  const ExrImage image = read_exr_channels(path);
  EXPECT_EQ(image.width, 1);
  EXPECT_EQ(image.height, 3);
  ASSERT_EQ(image.channels.size(), 1u);
  EXPECT_EQ(image.channels[0].first, "E_sky");
  EXPECT_EQ(image.channels[0].second, (std::vector<float>{4.0f, 5.0f, 6.0f}));
  EXPECT_EQ(test::list_dir(dir.path()), std::vector<std::string>{"g.exr"});
}

TEST(ExrWriter, BadInputThrowsAndWritesNothing) {
  test::TempDir dir;
  const auto path = dir.path() / "bad.exr";
  EXPECT_THROW(write_exr(path, 2, 2, {{"E_total", {1.0f, 2.0f, 3.0f}}}), std::invalid_argument);
  EXPECT_THROW(write_exr(path, 0, 2, {}), std::invalid_argument);
  EXPECT_THROW(write_exr(path, 1, 1, {{"E", {1.0f}}, {"E", {2.0f}}}), std::invalid_argument);
  EXPECT_TRUE(test::list_dir(dir.path()).empty());
}

TEST(ExrWriter, ReadingAMissingFileThrows) {
  test::TempDir dir;
  EXPECT_THROW(read_exr_channels(dir.path() / "missing.exr"), std::runtime_error);
}

}  // namespace
}  // namespace imrad
