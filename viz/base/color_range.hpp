#pragma once
// The value range a colour scale spans, linear or logarithmic. No VTK.
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace imrad {

// What one array holds over every block that has it.
struct ValueStats {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double min_positive = std::numeric_limits<double>::infinity();
  // Positive values by tenth of a decade from 1e-6 (the first bin takes all below, the last all
  // above 1e9): their quantiles, which a few specks near 0 do not move.
  static constexpr double kBinsPerDecade = 10.0, kLowestDecade = -6.0;
  std::array<std::uint32_t, 150> positive_bins{};

  void add(double value);
  bool empty() const { return !(min <= max); }
  // The value below which `fraction` of the positive values lie, to a tenth of a decade (the
  // bin's upper edge); 0 when there is none.
  double positive_quantile(double fraction) const;
};

struct ColorRange {
  double lo = 0.0, hi = 1.0;
};

// Smallest log-scale span, in decades below the maximum: a shadow at exactly 0 lux (or a
// speck at 1e-9) would otherwise push every lit value into the top colour.
inline constexpr double kMaxLogDecades = 4.0;

// Linear: [min, max]. Log: [max(min_positive, max·10^−4), max], all values below lo taking the
// lowest colour. A constant array gets a non-empty span (0 → [0, 1], v → v ± |v|/2).
ColorRange color_range(const ValueStats& stats, bool log_scale);

// Scalar bar labels: both ends of the range and, between them, round values (multiples of 1, 2
// or 5 × 10^k, about five of them; decades on a log scale, with 2 and 5 × 10^k when the range
// spans less than three), leaving out any that would crowd an end. Ascending.
std::vector<double> nice_ticks(const ColorRange& range, bool log_scale);

}  // namespace imrad
