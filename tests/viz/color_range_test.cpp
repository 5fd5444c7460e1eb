#include "viz/base/color_range.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace imrad {
namespace {

ValueStats stats_of(const std::vector<double>& values) {
  ValueStats stats;
  for (const double v : values) stats.add(v);
  return stats;
}

TEST(ColorRange, LinearSpansTheData) {
  const ColorRange r = color_range(stats_of({3.0, 0.0, 175.5, NAN}), false);  // NaN ignored
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_EQ(r.hi, 175.5);
}

TEST(ColorRange, LogStartsAtTheSmallestPositiveValue) {
  const ColorRange r = color_range(stats_of({0.0, 0.0, 2.5, 40.0, 1000.0}), true);
  EXPECT_EQ(r.lo, 2.5);
  EXPECT_EQ(r.hi, 1000.0);
}

TEST(ColorRange, LogSpansAtMostFourDecades) {
  const ColorRange r = color_range(stats_of({1e-9, 1.0, 500.0}), true);
  EXPECT_DOUBLE_EQ(r.lo, 500.0 * 1e-4);
  EXPECT_EQ(r.hi, 500.0);
}

TEST(ColorRange, DegenerateArraysStillGetASpan) {
  EXPECT_EQ(color_range(stats_of({0.0, 0.0}), false).hi, 1.0);
  const ColorRange constant = color_range(stats_of({100.0, 100.0}), false);
  EXPECT_EQ(constant.lo, 50.0);  // the value in the middle of the scale
  EXPECT_EQ(constant.hi, 150.0);
  const ColorRange log_constant = color_range(stats_of({100.0}), true);
  EXPECT_EQ(log_constant.lo, 10.0);
  EXPECT_EQ(log_constant.hi, 100.0);
  const ColorRange dark = color_range(stats_of({0.0, -1.0}), true);
  EXPECT_GT(dark.lo, 0.0);
  EXPECT_LT(dark.lo, dark.hi);
  EXPECT_TRUE(color_range(ValueStats{}, false).lo < color_range(ValueStats{}, false).hi);
}

TEST(NiceTicks, LinearTicksAreRoundBetweenTheEnds) {
  // Step: the 1/2/5 × 10^k nearest a sixth of the range (314.8 / 6 = 52 → 50); 300 is left
  // out for crowding the top end (within 8 % of the span).
  EXPECT_EQ(nice_ticks({0.0, 314.8}, false),
            (std::vector<double>{0.0, 50.0, 100.0, 150.0, 200.0, 250.0, 314.8}));
  EXPECT_EQ(nice_ticks({0.0, 1000.0}, false),
            (std::vector<double>{0.0, 200.0, 400.0, 600.0, 800.0, 1000.0}));
  // Decimal ticks come out as the doubles the literals denote.
  EXPECT_EQ(nice_ticks({-0.4, 0.3}, false),
            (std::vector<double>{-0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3}));
}

TEST(NiceTicks, LogTicksAreDecades) {
  EXPECT_EQ(nice_ticks({0.02, 500.0}, true),
            (std::vector<double>{0.02, 0.1, 1.0, 10.0, 100.0, 500.0}));
  // Less than three decades: 2 and 5 × 10^k too; 10 is left out for crowding 7.529.
  EXPECT_EQ(nice_ticks({7.529, 314.8}, true),
            (std::vector<double>{7.529, 20.0, 50.0, 100.0, 200.0, 314.8}));
}

}  // namespace
}  // namespace imrad
