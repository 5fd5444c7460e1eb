// The false-colour map: lightness rises with the value (a perceptual map prints in grey and
// never shows a brighter value darker), and the default scale turns log above 100:1.
#include "viz/base/colour_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace imrad {
namespace {

// CIE L* of an sRGB colour (IEC 61966-2-1 decoding, Rec. 709 luminance, CIE 1976 lightness).
double lightness(const std::array<double, 3>& srgb) {
  const auto linear = [](double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  const double y = 0.2126 * linear(srgb[0]) + 0.7152 * linear(srgb[1]) + 0.0722 * linear(srgb[2]);
  return y > 216.0 / 24389.0 ? 116.0 * std::cbrt(y) - 16.0 : y * 24389.0 / 27.0;
}

TEST(ColourMap, LightnessRisesInNearlyEvenStepsFromDarkToLight) {
  double previous = -1.0;
  for (int i = 0; i < 256; ++i) {
    const double l = lightness(perceptual_colour((i + 0.5) / 256.0));
    EXPECT_GT(l, previous) << "entry " << i;
    previous = l;
  }
  EXPECT_LT(lightness(perceptual_colour(0.0)), 3.0);
  EXPECT_GT(lightness(perceptual_colour(1.0)), 90.0);
  // Each quarter of the scale gains between 15 and 35 of the ~94 units.
  for (int q = 0; q < 4; ++q) {
    const double step =
        lightness(perceptual_colour((q + 1) / 4.0)) - lightness(perceptual_colour(q / 4.0));
    EXPECT_GT(step, 15.0) << "quarter " << q;
    EXPECT_LT(step, 35.0) << "quarter " << q;
  }
  // The top stays distinct from a white background.
  const auto top = perceptual_colour(1.0);
  EXPECT_LT(top[2], 0.8);
}

TEST(ColourMap, LogScaleWhenTheBrightestIsTenTimesTheMedian) {
  ValueStats shade_and_sun, room;
  for (double v : {0.0, 310.0, 400.0, 550.0, 800.0, 31000.0, 31000.0}) shade_and_sun.add(v);
  for (double v : {0.0, 1.0, 150.0, 200.0, 454.0}) room.add(v);
  EXPECT_TRUE(log_scale_suits(shade_and_sun));  // 31000 / 550
  EXPECT_FALSE(log_scale_suits(room));          // 454 / 150: 0 lux and a speck do not count
  EXPECT_FALSE(log_scale_suits(ValueStats{}));
  // A room of 100..450 lux with a few specks at 0.04: still linear.
  ValueStats specks;
  for (int i = 0; i < 1000; ++i) specks.add(100.0 + 0.35 * i);
  for (int i = 0; i < 10; ++i) specks.add(0.04);
  EXPECT_FALSE(log_scale_suits(specks));
  EXPECT_NEAR(specks.positive_quantile(0.5), 300.0, 0.26 * 300.0);  // a tenth of a decade
}

}  // namespace
}  // namespace imrad
