#include "viz/base/colour_map.hpp"

#include <algorithm>
#include <cmath>

namespace imrad {
namespace {

// sRGB control points at t = 0, 1/4, 1/2, 3/4, 1, chosen so that CIE L* rises in nearly equal
// steps (about 0, 21, 44, 68, 94): black, purple, crimson, orange, pale yellow.
constexpr std::array<std::array<double, 3>, 5> kControl = {{{0.0, 0.0, 4.0},
                                                            {80.0, 18.0, 110.0},
                                                            {185.0, 55.0, 85.0},
                                                            {245.0, 140.0, 30.0},
                                                            {252.0, 240.0, 140.0}}};

}  // namespace

std::array<double, 3> perceptual_colour(double t) {
  const double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (kControl.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), kControl.size() - 2);
  const double f = x - static_cast<double>(i);
  std::array<double, 3> rgb{};
  for (std::size_t c = 0; c < 3; ++c)
    rgb[c] = ((1.0 - f) * kControl[i][c] + f * kControl[i + 1][c]) / 255.0;
  return rgb;
}

bool log_scale_suits(const ValueStats& stats) {
  const double low = stats.positive_quantile(kLogScaleLowQuantile);
  return !stats.empty() && low > 0.0 && stats.max / low > kLogScaleAboveRatio;
}

}  // namespace imrad
