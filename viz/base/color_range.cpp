#include "viz/base/color_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace imrad {

void ValueStats::add(double value) {
  if (!std::isfinite(value)) return;
  min = std::min(min, value);
  max = std::max(max, value);
  if (value > 0.0) {
    min_positive = std::min(min_positive, value);
    const double bin = std::floor((std::log10(value) - kLowestDecade) * kBinsPerDecade);
    const auto last = static_cast<double>(positive_bins.size() - 1);
    ++positive_bins[static_cast<std::size_t>(std::clamp(bin, 0.0, last))];
  }
}

double ValueStats::positive_quantile(double fraction) const {
  std::uint64_t total = 0;
  for (std::uint32_t n : positive_bins) total += n;
  if (total == 0) return 0.0;
  const double wanted = fraction * static_cast<double>(total);
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < positive_bins.size(); ++i) {
    seen += positive_bins[i];
    if (static_cast<double>(seen) >= wanted)
      return std::pow(10.0, kLowestDecade + static_cast<double>(i + 1) / kBinsPerDecade);
  }
  return max;
}

ColorRange color_range(const ValueStats& stats, bool log_scale) {
  if (stats.empty()) return log_scale ? ColorRange{0.1, 1.0} : ColorRange{0.0, 1.0};
  if (log_scale) {
    if (!(stats.max > 0.0)) return {0.1, 1.0};  // nothing positive to show
    const double lo = std::max(stats.min_positive, stats.max * std::pow(10.0, -kMaxLogDecades));
    if (lo < stats.max) return {lo, stats.max};
    return {stats.max / 10.0, stats.max};  // constant: one decade below it
  }
  if (stats.min < stats.max) return {stats.min, stats.max};
  if (stats.min == 0.0) return {0.0, 1.0};             // all dark: the lowest colour
  const double half_span = std::abs(stats.min) * 0.5;  // constant: the middle colour
  return {stats.min - half_span, stats.max + half_span};
}

namespace {

// m × 10^e computed so that decimal values come out as the nearest double (0.3, not
// 0.30000000000000004): dividing by an exact power of ten rounds once.
double decimal(double m, int e) {
  return e >= 0 ? m * std::pow(10.0, e) : m / std::pow(10.0, -e);
}

struct Step {
  double mantissa;  // 1, 2 or 5
  int exponent;
};

// The 1, 2 or 5 × 10^k closest (by ratio) to `raw`.
Step nice_step(double raw) {
  const int e = static_cast<int>(std::floor(std::log10(raw)));
  Step best{1.0, e};
  double best_error = std::numeric_limits<double>::infinity();
  for (const Step candidate : {Step{1.0, e}, Step{2.0, e}, Step{5.0, e}, Step{1.0, e + 1}}) {
    const double error = std::abs(std::log(decimal(candidate.mantissa, candidate.exponent) / raw));
    if (error < best_error) {
      best = candidate;
      best_error = error;
    }
  }
  return best;
}

}  // namespace

std::vector<double> nice_ticks(const ColorRange& range, bool log_scale) {
  std::vector<double> ticks{range.lo};
  if (!(range.lo < range.hi)) return ticks;
  // "Crowding" is measured where the bar draws it: in log10 units on a log scale.
  const auto position = [&](double v) { return log_scale ? std::log10(v) : v; };
  const double span = position(range.hi) - position(range.lo);
  const auto add_inner = [&](double v) {
    const double p = position(v);
    if (p - position(range.lo) > 0.08 * span && position(range.hi) - p > 0.08 * span) {
      ticks.push_back(v);
    }
  };
  if (log_scale && range.lo > 0.0) {
    const bool dense = span < 3.0;
    for (int e = static_cast<int>(std::floor(std::log10(range.lo))); decimal(1.0, e) < range.hi;
         ++e) {
      for (const double m : {1.0, 2.0, 5.0}) {
        if (m != 1.0 && !dense) continue;
        const double v = decimal(m, e);
        if (v > range.lo && v < range.hi) add_inner(v);
      }
    }
  } else {
    const Step step = nice_step((range.hi - range.lo) / 6.0);
    const double size = decimal(step.mantissa, step.exponent);
    for (double k = std::ceil(range.lo / size); k * size < range.hi; k += 1.0) {
      add_inner(k == 0.0 ? 0.0 : decimal(k * step.mantissa, step.exponent));  // no "-0"
    }
  }
  ticks.push_back(range.hi);
  return ticks;
}

}  // namespace imrad
