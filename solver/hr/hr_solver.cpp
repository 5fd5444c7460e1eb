#include "solver/hr/hr_solver.hpp"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "solver/hr/hr_solution.hpp"
#include "solver/shooting/direct_emitters.hpp"

namespace imrad {
namespace {

using Clock = std::chrono::steady_clock;
// Source-link samples at most this far apart on large patches (hr_source_sample_points).
constexpr double kSourceSampleSpacing_m = 0.5;
// The ε at which HR's smallest leaves are min_sample_distance across (hr_settings_from).
constexpr double kMinEdgeEpsilon = 0.01;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

class HrRun {
 public:
  HrRun(const PreparedScene& scene, Stats& stats, const HrSettings& settings,
        const ProgressCallback& progress)
      : scene_(scene),
        stats_(stats),
        settings_(settings),
        progress_(progress),
        start_(Clock::now()) {
    result_.hierarchy = HrHierarchy(scene.bands());
  }

  HrSolveResult run();

 private:
  const Vec3& normal(std::int32_t n) const {
    return scene_.receivers()[static_cast<std::size_t>(h().node(n).surface)].normal;
  }
  const ReceiverSurface& receiver(std::int32_t n) const {
    return scene_.receivers()[static_cast<std::size_t>(h().node(n).surface)];
  }
  HrHierarchy& h() { return result_.hierarchy; }
  const HrHierarchy& h() const { return result_.hierarchy; }
  bool splittable(std::int32_t n) const {
    return h().node(n).area_m2 > 2.0 * settings_.min_area_m2 &&
           h().node(n).depth < settings_.max_depth;
  }
  double photometric(std::span<const double> bands) const {
    return photometric_value(bands, scene_.photopic_weights());
  }
  void report(const std::string& phase, std::size_t done, std::size_t total, int sweep,
              double ratio);

  void build_roots();
  void build_source_links();
  bool refine_surface_links(bool initial);
  double sweep();
  void sort_links();

  const PreparedScene& scene_;
  Stats& stats_;
  GatherSettings gather_;
  HrSettings settings_;
  const ProgressCallback& progress_;
  Clock::time_point start_;
  HrSolveResult result_;
  std::vector<std::int32_t> link_offsets_, source_offsets_;
  double source_flux_lm_ = 0.0;
  std::uint64_t sample_points_ = 0;
  int sweeps_ = 0;
};

void HrRun::report(const std::string& phase, std::size_t done, std::size_t total, int sweep,
                   double ratio) {
  if (!progress_) return;
  ProgressEvent e;
  e.phase = phase;
  e.iteration = sweep;
  e.done = done;
  e.total = total;
  e.residue_ratio = ratio;
  e.threshold = settings_.epsilon;
  e.elapsed_s = seconds_since(start_);
  progress_(e);
}

void HrRun::build_roots() {
  double area_m2 = 0.0;
  for (const ReceiverSurface& r : scene_.receivers()) {
    if (!r.active()) continue;
    for (const Polygon& piece : r.pieces) {
      const std::int32_t n = h().add_root(piece, r.normal, r.surface_id);
      for (std::size_t b = 0; b < r.exitance_lm_m2.size(); ++b)
        h().radiosity(n)[b] = r.exitance_lm_m2[b];
    }
    area_m2 += r.area_m2;
  }
  source_flux_lm_ = scene_.total_source_flux_lm();
  result_.reference_lux = area_m2 > 0.0 ? source_flux_lm_ / area_m2 : 0.0;
}

// Source links, refined to completion in waves: each wave evaluates its (node, layer) pairs in
// parallel on the current hierarchy, then splits serially where the spread is too large.
void HrRun::build_source_links() {
  struct Pending {
    std::int32_t node;
    int set;
  };
  std::vector<int> layers;
  std::vector<EmitterSet> sets;
  for (std::size_t l = 0; l < scene_.layer_count(); ++l) {
    EmitterSet set = direct_emitter_set(scene_, static_cast<int>(l), nullptr);
    set.surfaces.clear();  // luminous surfaces are nodes of the hierarchy, linked like any other
    if (set.luminaires.empty() && set.natural.part == NaturalPart::none) continue;
    layers.push_back(static_cast<int>(l));
    sets.push_back(std::move(set));
  }
  std::vector<Pending> wave;
  for (std::int32_t r : h().roots())
    for (std::size_t k = 0; k < sets.size(); ++k) wave.push_back({r, static_cast<int>(k)});
  const auto nb = static_cast<std::size_t>(scene_.bands());
  const double threshold_lux = settings_.epsilon * result_.reference_lux;
  while (!wave.empty()) {
    std::vector<HrSourceLink> evaluated(wave.size());
    std::vector<std::uint8_t> reaches(wave.size(), 0);
    std::vector<std::uint32_t> sampled(wave.size(), 0);
    tbb::parallel_for(std::size_t{0}, wave.size(), [&](std::size_t i) {
      const HrNode& node = h().node(wave[i].node);
      CullCounters cull;
      EmitterIlluminance source(sets[static_cast<std::size_t>(wave[i].set)], scene_.bands(),
                                normal(wave[i].node), {node.polygon}, -1, scene_.rays(),
                                scene_.visibility(), gather_, cull, scene_.occluders());
      if (source.nothing_reaches()) return;
      const WeightedPoints samples = hr_source_sample_points(node, kSourceSampleSpacing_m);
      const std::vector<Vec3>& points = samples.points;
      sampled[i] = static_cast<std::uint32_t>(points.size());
      std::vector<double> values(points.size() * nb);
      source.evaluate(points, values);
      HrSourceLink& link = evaluated[i];
      link.receiver = wave[i].node;
      link.layer = layers[static_cast<std::size_t>(wave[i].set)];
      std::vector<double> mean(nb, 0.0);
      for (std::size_t p = 0; p < points.size(); ++p)
        for (std::size_t b = 0; b < nb; ++b) mean[b] += samples.weights[p] * values[p * nb + b];
      const double mean_lux = photometric(mean);
      double spread = 0.0;
      for (std::size_t p = 0; p < points.size(); ++p)
        spread = std::max(spread, std::abs(photometric({values.data() + p * nb, nb}) - mean_lux));
      link.irradiance.assign(mean.begin(), mean.end());
      link.spread_lux = static_cast<float>(spread);
      reaches[i] = mean_lux > 0.0 || spread > 0.0 ? 1 : 0;
    });
    for (const std::uint32_t n : sampled) sample_points_ += n;
    std::vector<Pending> next;
    for (std::size_t i = 0; i < wave.size(); ++i) {
      if (!reaches[i]) continue;
      if (static_cast<double>(evaluated[i].spread_lux) > threshold_lux &&
          splittable(wave[i].node)) {
        const std::int32_t c = h().subdivide(wave[i].node, normal(wave[i].node));
        next.push_back({c, wave[i].set});
        next.push_back({c + 1, wave[i].set});
      } else {
        result_.source_links.push_back(std::move(evaluated[i]));
      }
    }
    report("hr source links: " + std::to_string(result_.source_links.size()) + " made, " +
               std::to_string(next.size()) + " to refine",
           0, 0, 0, 0.0);
    wave = std::move(next);
  }
}

// One refinement pass over the surface links with the current radiosities (HSA's Refine):
// a link whose oracle fails is replaced by links to the children of its larger end.
bool HrRun::refine_surface_links(bool initial) {
  std::vector<HrLink> wave;
  if (initial) {
    for (std::int32_t q : h().roots())
      for (std::int32_t p : h().roots()) {
        if (h().node(p).surface == h().node(q).surface) continue;
        if (!receiver(p).reflects() && !receiver(p).emits()) continue;
        wave.push_back(HrLink{q, p, 0.0f, 0.0f});
      }
  }
  const double threshold_lux = settings_.epsilon * result_.reference_lux;
  const auto oracle_fails = [&](const HrLink& link) {
    const double b = photometric(h().radiosity(link.source));
    // BF (HSA 1991): the transfer's size bounds its error; the variant: its spread over the
    // receiver (the seed paper's "illuminance constant" test, absolute threshold ε E_ref),
    // all of it when a shadow ray was blocked: four rays that all hit an occluder from one
    // side of a shadow edge do not show the node is dark on the other side.
    const double error_lux =
        settings_.criterion == HrCriterion::bf
            ? b * static_cast<double>(link.form_factor)
            : b * (static_cast<double>(link.form_factor_spread) *
                       static_cast<double>(link.visibility) +
                   (link.visibility < 1.0f ? static_cast<double>(link.form_factor) : 0.0));
    return error_lux > threshold_lux;
  };
  // Children links of a failed link; false when neither end can be split.
  std::vector<HrLink> next;
  const auto split = [&](const HrLink& link) {
    const std::int32_t q = link.receiver, p = link.source;
    const bool split_receiver =
        splittable(q) && (!splittable(p) || h().node(q).area_m2 >= h().node(p).area_m2);
    if (split_receiver) {
      const std::int32_t c = h().subdivide(q, normal(q));
      next.push_back(HrLink{c, p, 0.0f, 0.0f});
      next.push_back(HrLink{c + 1, p, 0.0f, 0.0f});
      return true;
    }
    if (splittable(p)) {
      const std::int32_t c = h().subdivide(p, normal(p));
      next.push_back(HrLink{q, c, 0.0f, 0.0f});
      next.push_back(HrLink{q, c + 1, 0.0f, 0.0f});
      return true;
    }
    return false;
  };

  bool refined = false;
  if (!initial) {
    std::vector<HrLink> kept;
    kept.reserve(result_.links.size());
    for (const HrLink& link : result_.links)
      if (!(oracle_fails(link) && split(link))) kept.push_back(link);
    refined = !next.empty();
    result_.links = std::move(kept);
    wave = std::move(next);
    next.clear();
  }
  const double epsilon_m = scene_.visibility().ray_epsilon_m;
  while (!wave.empty()) {
    tbb::parallel_for(std::size_t{0}, wave.size(), [&](std::size_t i) {
      HrLink& link = wave[i];
      evaluate_surface_link(h().node(link.receiver), normal(link.receiver), h().node(link.source),
                            normal(link.source), scene_.rays(), epsilon_m,
                            settings_.visibility_rays, link);
    });
    for (const HrLink& link : wave) {
      if (!(link.form_factor > 0.0f)) continue;  // facing away: no exchange
      if (oracle_fails(link) && split(link)) {
        refined = true;
      } else {
        result_.links.push_back(link);
      }
    }
    report("hr links: " + std::to_string(result_.links.size()) + " made, " +
               std::to_string(next.size()) + " to evaluate",
           0, 0, 0, 0.0);
    wave = std::move(next);
    next.clear();
  }
  sort_links();
  return refined;
}

void HrRun::sort_links() {
  const auto by_receiver = [](const auto& a, const auto& b) { return a.receiver < b.receiver; };
  std::stable_sort(result_.links.begin(), result_.links.end(), by_receiver);
  std::stable_sort(result_.source_links.begin(), result_.source_links.end(), by_receiver);
  const std::size_t n = h().size();
  const auto offsets = [n](const auto& links, std::vector<std::int32_t>& out) {
    out.assign(n + 1, 0);
    for (const auto& l : links) ++out[static_cast<std::size_t>(l.receiver) + 1];
    for (std::size_t i = 0; i < n; ++i) out[i + 1] += out[i];
  };
  offsets(result_.links, link_offsets_);
  offsets(result_.source_links, source_offsets_);
}

// Gather (Jacobi: every receiver from the radiosities of the previous sweep), then push-pull:
// irradiance pushed down to the leaves, B = ρE + M there, pulled up as area-weighted means.
// Returns Σ_leaves A |ΔB| (photometric lm).
double HrRun::sweep() {
  const auto nb = static_cast<std::size_t>(scene_.bands());
  HrHierarchy& hh = h();
  tbb::parallel_for(std::size_t{0}, hh.size(), [&](std::size_t q) {
    const auto g = hh.gathered(static_cast<std::int32_t>(q));
    std::fill(g.begin(), g.end(), 0.0);
    for (auto k = link_offsets_[q]; k < link_offsets_[q + 1]; ++k) {
      const HrLink& link = result_.links[static_cast<std::size_t>(k)];
      const double t = static_cast<double>(link.form_factor) * static_cast<double>(link.visibility);
      const auto b = std::as_const(hh).radiosity(link.source);
      for (std::size_t i = 0; i < nb; ++i) g[i] += t * b[i];
    }
    for (auto k = source_offsets_[q]; k < source_offsets_[q + 1]; ++k) {
      const HrSourceLink& link = result_.source_links[static_cast<std::size_t>(k)];
      for (std::size_t i = 0; i < nb; ++i) g[i] += static_cast<double>(link.irradiance[i]);
    }
  });
  result_.last_change_lm.assign(hh.size(), 0.0);
  const auto& weights = scene_.photopic_weights();
  // Push-pull per root; roots are independent subtrees. The change is summed in a fixed
  // order (deterministic reduce, fixed grain): the sweep count, and so the result, must not
  // depend on how threads split the roots.
  const std::vector<std::int32_t>& roots = hh.roots();
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, roots.size(), 16), 0.0,
      [&](const tbb::blocked_range<std::size_t>& range, double change) {
        std::vector<double> down(nb, 0.0);
        for (std::size_t r = range.begin(); r != range.end(); ++r) {
          // Iterative DFS: (node, visited-children flag); irradiance of a node = parent's + own.
          std::vector<std::pair<std::int32_t, bool>> stack = {{roots[r], false}};
          while (!stack.empty()) {
            auto [n, done] = stack.back();
            stack.pop_back();
            const HrNode& node = hh.node(n);
            if (!done) {
              const auto e = hh.irradiance(n);
              const auto g = hh.gathered(n);
              for (std::size_t b = 0; b < nb; ++b)
                e[b] = g[b] + (node.parent >= 0 ? hh.irradiance(node.parent)[b] : 0.0);
              if (node.leaf()) {
                const ReceiverSurface& s =
                    scene_.receivers()[static_cast<std::size_t>(node.surface)];
                const auto bb = hh.radiosity(n);
                double delta = 0.0;
                for (std::size_t b = 0; b < nb; ++b) {
                  const double value = s.reflectance[b] * e[b] + s.exitance_lm_m2[b];
                  delta += weights[b] * std::abs(value - bb[b]);
                  bb[b] = value;
                }
                result_.last_change_lm[static_cast<std::size_t>(n)] = delta * node.area_m2;
                change += delta * node.area_m2;
              } else {
                stack.push_back({n, true});
                stack.push_back({node.first_child, false});
                stack.push_back({node.first_child + 1, false});
              }
            } else {
              const HrNode& a = hh.node(node.first_child);
              const HrNode& c = hh.node(node.first_child + 1);
              const auto bb = hh.radiosity(n);
              for (std::size_t b = 0; b < nb; ++b)
                bb[b] = (a.area_m2 * hh.radiosity(node.first_child)[b] +
                         c.area_m2 * hh.radiosity(node.first_child + 1)[b]) /
                        (a.area_m2 + c.area_m2);
            }
          }
        }
        return change;
      },
      std::plus<>());
}

HrSolveResult HrRun::run() {
  Stats& stats = stats_;
  stats.method = "hr";
  const auto links_start = Clock::now();
  build_roots();
  build_source_links();
  double links_s = seconds_since(links_start);
  double gather_s = 0.0;
  refine_surface_links(true);
  links_s = seconds_since(links_start);
  double ratio = 1.0;
  bool refined = false;
  const double target = 0.1 * settings_.convergence;  // sweeps are cheap; converge well past it
  for (int pass = 0;; ++pass) {
    const auto gather_start = Clock::now();
    for (int s = 0; s < settings_.max_sweeps; ++s) {
      const double change_lm = sweep();
      ++sweeps_;
      ratio = source_flux_lm_ > 0.0 ? change_lm / source_flux_lm_ : 0.0;
      if (ratio < target) break;
      if (sweeps_ % 10 == 0) report("hr gather", 0, 0, sweeps_, ratio);
    }
    gather_s += seconds_since(gather_start);
    report("hr gather (pass " + std::to_string(pass + 1) + ")", 0, 0, sweeps_, ratio);
    // Re-refine with the radiosities just gathered (the first links saw only the emitters'
    // exitance); stop when no link fails its oracle any more.
    if (pass + 1 >= settings_.max_refinement_passes) break;
    const auto refine_start = Clock::now();
    refined = refine_surface_links(false);
    links_s += seconds_since(refine_start);
    if (!refined) break;
  }
  stats.iterations = sweeps_;
  stats.convergence_ratio = ratio;
  stats.stop_reason = source_flux_lm_ <= 0.0 ? "no_sources"
                      : ratio < target       ? "converged"
                                             : "max_iterations";
  stats.wall_s["links"] = links_s;
  stats.wall_s["gather"] = gather_s;
  stats.sample_points = sample_points_;
  return std::move(result_);
}

}  // namespace

HrSettings hr_settings_from(const SolverSettings& settings) {
  HrSettings hr;
  hr.epsilon = settings.relative_error;
  // A_ε: HR's leaves are constant, so their size bounds the error at corners and shadow edges
  // however small ε gets; below ε = 1% (the seed paper's threshold, where min_sample_distance
  // applies) the minimum edge therefore shrinks with ε: h = d · ε / 1%.
  const double edge_m =
      settings.min_sample_distance * std::min(1.0, settings.relative_error / kMinEdgeEpsilon);
  hr.min_area_m2 = edge_m * edge_m;
  hr.convergence = settings.convergence;
  hr.criterion =
      settings.hr_criterion == "illuminance" ? HrCriterion::illuminance : HrCriterion::bf;
  return hr;
}

std::shared_ptr<HrSolution> solve_hr(const PreparedScene& scene, const HrSettings& settings,
                                     const ProgressCallback& progress, Stats& stats) {
  HrRun run(scene, stats, settings, progress);
  auto solution = std::make_shared<HrSolution>(scene, run.run());
  solution->fill_stats(stats);
  return solution;
}

}  // namespace imrad
