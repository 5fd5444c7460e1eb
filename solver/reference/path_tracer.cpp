#include "solver/reference/path_tracer.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace imrad {
namespace {

// Mean and sum of squared deviations of every column of a run of paths (Welford 1962), merged
// in a fixed order (Chan, Golub & LeVeque 1979) so the result does not depend on threads.
struct RunningStats {
  std::uint64_t count = 0;
  std::vector<double> mean, m2;

  explicit RunningStats(std::size_t columns) : mean(columns, 0.0), m2(columns, 0.0) {}
  void add(std::span<const double> values) {
    ++count;
    const double inv = 1.0 / static_cast<double>(count);
    for (std::size_t c = 0; c < values.size(); ++c) {
      const double delta = values[c] - mean[c];
      mean[c] += delta * inv;
      m2[c] += delta * (values[c] - mean[c]);
    }
  }
  void merge(const RunningStats& other) {
    if (other.count == 0) return;
    const double na = static_cast<double>(count), nb = static_cast<double>(other.count);
    const double n = na + nb;
    for (std::size_t c = 0; c < mean.size(); ++c) {
      const double delta = other.mean[c] - mean[c];
      mean[c] += delta * nb / n;
      m2[c] += other.m2[c] + delta * delta * na * nb / n;
    }
    count += other.count;
  }
  double standard_error(std::size_t c) const {
    if (count < 2) return 0.0;
    const double n = static_cast<double>(count);
    return std::sqrt(std::max(0.0, m2[c]) / (n - 1.0) / n);
  }
};

}  // namespace

std::vector<int> reference_layers(const PreparedScene& prepared) {
  const Scene& scene = prepared.scene();
  const SkyModel* sky = prepared.sky();
  int sky_layer = -1;
  if (sky != nullptr && scene.sky && sky->ground_luminance_cd_m2() > 0.0)
    sky_layer = scene.find_layer(scene.sky->sky_layer);  // the ground lights even a dark sky
  std::vector<int> out;
  for (std::size_t l = 0; l < prepared.layer_count(); ++l) {
    const int layer = static_cast<int>(l);
    bool emits = prepared.layer_has_sources(layer) || layer == sky_layer;
    for (const ReceiverSurface& r : prepared.receivers())
      emits = emits || (r.layer == layer && r.active() && r.reflects());
    if (emits) out.push_back(layer);
  }
  return out;
}

ReferenceResult trace_reference(const PreparedScene& prepared,
                                const std::vector<ProbePoint>& points,
                                const ReferenceSettings& settings) {
  if (settings.samples < 2)
    throw std::invalid_argument("the reference needs at least 2 samples per point");
  if (settings.samples_per_block < 1)
    throw std::invalid_argument("samples_per_block must be at least 1");
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };

  ReferenceResult result;
  result.layers = reference_layers(prepared);
  for (int l : result.layers)
    result.layer_names.push_back(prepared.scene().layers[static_cast<std::size_t>(l)].name);
  const PathEstimator estimator(prepared, result.layers, settings.path);
  const std::size_t columns = estimator.columns();
  const std::size_t stats_columns = columns + 1;  // the layers, then the total

  const auto per_block = static_cast<std::size_t>(settings.samples_per_block);
  std::vector<RunningStats> point_stats(points.size(), RunningStats(stats_columns));

  // One round: samples [from[p], to[p]) of every point, in blocks (the unit of parallel work),
  // merged into point_stats in block order so the numbers do not depend on threads.
  struct Block {
    std::size_t point, begin, end;
  };
  std::size_t round_index = 0;
  const auto run_round = [&](const std::vector<std::size_t>& from,
                             const std::vector<std::size_t>& to) {
    std::vector<Block> work;
    for (std::size_t p = 0; p < points.size(); ++p)
      for (std::size_t b = from[p]; b < to[p]; b += per_block)
        work.push_back({p, b, std::min(to[p], b + per_block)});
    std::vector<RunningStats> block_stats(work.size(), RunningStats(stats_columns));
    // Chunks between progress reports (about 100 per round).
    const std::size_t chunk = std::max<std::size_t>(16, (work.size() + 99) / 100);
    for (std::size_t first = 0; first < work.size(); first += chunk) {
      const std::size_t last = std::min(work.size(), first + chunk);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(first, last, 1),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          PathScratch scratch;
                          std::vector<double> values(stats_columns);
                          for (std::size_t item = range.begin(); item != range.end(); ++item) {
                            const Block& w = work[item];
                            const ProbePoint& p = points[w.point];
                            for (std::size_t sample = w.begin; sample < w.end; ++sample) {
                              PathRng rng(settings.seed, w.point, sample);
                              std::fill(values.begin(), values.end(), 0.0);
                              estimator.trace(p.position, p.normal, rng, scratch,
                                              std::span<double>(values.data(), columns));
                              double total = 0.0;
                              for (std::size_t c = 0; c < columns; ++c) total += values[c];
                              values[columns] = total;
                              block_stats[item].add(values);
                            }
                          }
                        });
      if (settings.progress) {
        ProgressEvent e;
        e.phase = (round_index == 0 ? "reference " : "reference (more paths where noisy) ") +
                  std::to_string(work[last - 1].point + 1) + "/" + std::to_string(points.size()) +
                  " points";
        e.iteration = static_cast<int>(round_index);
        e.elapsed_s = elapsed_s();
        settings.progress(e);
      }
    }
    for (std::size_t item = 0; item < work.size(); ++item)
      point_stats[work[item].point].merge(block_stats[item]);
    ++round_index;
  };

  std::vector<std::size_t> from(points.size(), 0),
      to(points.size(), static_cast<std::size_t>(settings.samples));
  run_round(from, to);
  // Adaptive rounds: a point whose relative standard error of E_total is above the target
  // gets the paths σ ∝ 1/√N says it needs (+10%), up to max_samples.
  const auto cap = static_cast<std::size_t>(std::max(settings.samples, settings.max_samples));
  for (int extra = 0; extra < 3 && settings.target_relative_error > 0.0; ++extra) {
    bool any = false;
    for (std::size_t p = 0; p < points.size(); ++p) {
      from[p] = to[p];
      const double mean = point_stats[p].mean[columns];
      const double relative = mean > 0.0 ? point_stats[p].standard_error(columns) / mean : 0.0;
      if (relative <= settings.target_relative_error || to[p] >= cap) continue;
      const double ratio = relative / settings.target_relative_error;
      const auto wanted =
          static_cast<std::size_t>(std::ceil(1.1 * ratio * ratio * static_cast<double>(to[p])));
      to[p] = std::min(cap, ((wanted + per_block - 1) / per_block) * per_block);
      any = any || to[p] > from[p];
    }
    if (!any) break;
    run_round(from, to);
  }

  for (std::size_t point = 0; point < points.size(); ++point) {
    const RunningStats& stats = point_stats[point];
    result.total_lux.push_back(stats.mean[columns]);
    result.total_stderr_lux.push_back(stats.standard_error(columns));
    std::vector<double> lux(columns), error(columns);
    for (std::size_t c = 0; c < columns; ++c) {
      lux[c] = stats.mean[c];
      error[c] = stats.standard_error(c);
    }
    result.lux.push_back(std::move(lux));
    result.stderr_lux.push_back(std::move(error));
    result.point_paths.push_back(stats.count);
    result.paths += stats.count;
  }
  result.rays_cast = estimator.rays_cast();
  result.wall_s = elapsed_s();
  return result;
}

}  // namespace imrad
