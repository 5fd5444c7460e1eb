#pragma once
// The false-colour PNG of a luminance picture: the image mapped by the viewer's colour scale
// (blue low → red high, linear or log) with a legend strip on the right holding the scalar bar
// in the array's unit. Drawn into an image with VTK's FreeType text, so no X display is needed.
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "viz/base/color_range.hpp"
#include "viz/render/luminance_image.hpp"

namespace imrad {

// Pixels without a value (sky, back faces, blocks without the array) are drawn in this colour,
// apart from every colour of the scale.
inline constexpr std::array<unsigned char, 3> kNoValueRgb{0, 0, 0};

struct FalseColourSettings {
  std::string array_name;  // legend title and unit (array_units.hpp)
  bool log_scale = false;
  std::optional<ColorRange> range;  // default: false_colour_range of the image
};

// What the surface pixels (those with a value) hold, and color_range over them.
ValueStats surface_value_stats(const LuminanceImage& image);
ColorRange false_colour_range(const LuminanceImage& image, bool log_scale);

// The scale's colour of a value: 256 steps as the viewer's lookup table; values outside the
// range take the end colours (on a log scale, values ≤ 0 the lowest).
std::array<unsigned char, 3> false_colour(double value, const ColorRange& range, bool log_scale);

struct FalseColourLayout {
  int width = 0, height = 0;  // of the PNG: the picture at its top left, the legend right of it
};

// Writes the PNG atomically; throws std::runtime_error when it cannot be written.
FalseColourLayout write_false_colour_png(const LuminanceImage& image,
                                         const FalseColourSettings& settings,
                                         const std::filesystem::path& png_path);

}  // namespace imrad
