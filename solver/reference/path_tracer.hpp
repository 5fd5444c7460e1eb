#pragma once
// The path-traced illuminance reference (docs/maintainer/reference.md): Monte Carlo illuminance at
// probe points, per emitting layer, with a standard error for every value; independent of any mesh,
// the ground truth the interaction-mesh solver and the HR baseline are measured against.
#include <cstdint>
#include <string>
#include <vector>

#include "solver/progress.hpp"
#include "solver/reference/path_estimator.hpp"
#include "solver/results/results_builder.hpp"

namespace imrad {

// Paths per point in the first round; noisy points then get more (target_relative_error).
inline constexpr int kDefaultReferenceSamples = 16384;

struct ReferenceSettings {
  int samples = kDefaultReferenceSamples;  // paths per point, >= 2 (the first round)
  // Points whose relative standard error of E_total is still above this get more paths, in up
  // to three further rounds, until they meet it or have max_samples (0: no further rounds).
  double target_relative_error = 0.003;
  int max_samples = 16 * kDefaultReferenceSamples;
  std::uint64_t seed = 1;
  // Paths are traced in blocks of this many per point; the block is the unit of parallel work,
  // fixed so that results do not depend on the number of threads.
  int samples_per_block = 64;
  PathSettings path;
  ProgressCallback progress;  // phase "reference", from the calling thread
};

struct ReferenceResult {
  std::vector<int> layers;  // columns: emitting layers, in layer order
  std::vector<std::string> layer_names;
  std::vector<double> total_lux, total_stderr_lux;   // per point
  std::vector<std::vector<double>> lux, stderr_lux;  // [point][column]
  std::vector<std::uint64_t> point_paths;            // paths traced per point
  std::uint64_t paths = 0;
  std::uint64_t rays_cast = 0;
  double wall_s = 0.0;
};

// The layers the reference splits light into, the ones `imrad probe` reports for a solved
// state: layers with sources (luminaires, luminous surfaces, sky, sun) and layers with a
// reflecting surface (the probe lists those once they have shot).
std::vector<int> reference_layers(const PreparedScene& prepared);

// Traces settings.samples paths from every point (light arriving on the side its unit normal
// faces). The standard error is that of the mean of independent paths: √(s² / N).
// Throws std::invalid_argument for samples < 2 or samples_per_block < 1.
ReferenceResult trace_reference(const PreparedScene& prepared,
                                const std::vector<ProbePoint>& points,
                                const ReferenceSettings& settings);

}  // namespace imrad
