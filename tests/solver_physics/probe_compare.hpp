#pragma once
// Comparing two solutions at probe points, for the tests of changes against scratch solves.
#include <cmath>

#include "solver/results/results_builder.hpp"

namespace imrad::testing {

// RMS of the difference in total illuminance, relative to b's mean.
inline double rms_relative(const ProbeResult& a, const ProbeResult& b) {
  double sum = 0.0, mean = 0.0;
  for (std::size_t i = 0; i < a.total_lux.size(); ++i) {
    sum += std::pow(a.total_lux[i] - b.total_lux[i], 2);
    mean += b.total_lux[i];
  }
  mean /= static_cast<double>(a.total_lux.size());
  return std::sqrt(sum / static_cast<double>(a.total_lux.size())) / mean;
}

}  // namespace imrad::testing
