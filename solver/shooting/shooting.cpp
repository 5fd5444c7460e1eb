#include "solver/shooting/shooting.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "solver/mesh/mesh_sum.hpp"
#include "solver/shooting/energy_ledger.hpp"
#include "solver/shooting/escape_estimate.hpp"
#include "solver/shooting/residues.hpp"
#include "solver/shooting/shot_meshes.hpp"

namespace imrad {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Forwards evaluations, noting whether any value was positive.
class LitRecorder final : public PointIlluminance {
 public:
  explicit LitRecorder(PointIlluminance& inner) : inner_(inner) {}
  int band_count() const override { return inner_.band_count(); }
  void evaluate(std::span<const Vec3> points, std::span<double> out) override {
    inner_.evaluate(points, out);
    for (double v : out) lit = lit || v > 0.0;
  }
  bool lit = false;

 private:
  PointIlluminance& inner_;
};

int pick_layer(const ImState& state) {
  int best = -1;
  double best_res = 0.0;
  for (std::size_t l = 0; l < state.layer_count(); ++l) {
    const double res = state.layer_residue(static_cast<int>(l));
    if (res > best_res) {
      best_res = res;
      best = static_cast<int>(l);
    }
  }
  return best;
}

}  // namespace

double multigrid_threshold(double residue_ratio, const SolverSettings& settings,
                           const ShootingOptions& options) {
  const double fine = settings.relative_error;
  if (!options.multigrid) return fine;
  const double coarse = std::max(fine, options.coarsest_threshold);
  return std::clamp(fine * std::sqrt(std::max(residue_ratio, 0.0) / 0.01), fine, coarse);
}

double shoot_layer(ImState& state, int l, double threshold,
                   const EnergyConservation& conservation) {
  const auto start = Clock::now();
  LayerRecord& layer = state.layer(l);
  // RM(·,R) keeps what R's layer shoots with now (paper: the copy made just before the
  // layer's selection), so res(l,R) for R in l later measures the light l sent to itself.
  for (int s : state.sources(l).surfaces) state.copy_meshes_into_residual(s);
  const EmitterSet sources = state.emitter_set(l, true);
  double sent_lm = 0.0;
  for (const LuminaireEmitter* e : sources.luminaires)
    sent_lm += e->luminaire.distribution.total_flux_lm();
  for (const auto& t : sources.surfaces) sent_lm += t->flux_lm;

  const auto& receivers = state.prepared().receivers();
  std::vector<ReceiverOutcome> outcomes = build_meshes(state, sources, threshold);
  const double raw_lm = outcomes_flux_lm(state, outcomes);
  const double escaped_lm = escaped_flux_lm(state, sources, conservation.rays_per_leaf);
  double factor = 1.0;
  if (conservation.enabled && !direct_light(sources) && sent_lm > 0.0)
    factor = conserve_energy(state, sources, sent_lm, raw_lm, escaped_lm, conservation, outcomes);
  layer.raw_received_lm = raw_lm;
  layer.received_lm = factor * raw_lm;
  layer.abs_raw_received_lm = std::abs(raw_lm);
  for (std::size_t i = 0; i < receivers.size(); ++i)
    state.set_mesh(l, receivers[i].surface_id, std::move(outcomes[i].mesh));
  update_residues_after_shot(state, l);
  if (state.sources(l).natural != NaturalPart::none) {
    // Natural light: what entered the scene is what the surfaces received.
    sent_lm = received_flux_lm(state, l);
    state.scene_for_change().layer(l).source_flux_lm = sent_lm;
  }
  layer.sources_shot = true;
  layer.shots += 1;
  layer.last_threshold = threshold;
  layer.sent_flux_lm = sent_lm;
  layer.escaped_lm = escaped_lm;
  book_shot(state, l, sent_lm, escaped_lm);
  return seconds_since(start);
}

double shoot_layer_delta(ImState& state, int l, double threshold,
                         const EnergyConservation& conservation) {
  const auto start = Clock::now();
  LayerRecord& layer = state.layer(l);
  // ρ Σ (IM − RM), taken before RM(·,R) ← IM(·,R) for R in l makes it zero.
  std::vector<EmitterSet> parts{state.delta_emitter_set(l)};
  double sent_lm = 0.0, sent_abs_lm = 0.0;
  for (const auto& t : parts.front().surfaces) {
    sent_lm += t->flux_lm;
    sent_abs_lm += t->abs_flux_lm;
  }
  // A change of both signs (a sun patch gone here, come there) is shot as its positive and its
  // negative part, each renormalised on its own: the kernels lose a fraction of |ΔM|, which a
  // rescale of the net ΔM cannot restore (measured: 1.5 klm of a net 8.9 klm lost, of 64 klm
  // moved, after the sun went from 10° to 3°).
  if (std::abs(sent_lm) < 0.98 * sent_abs_lm)
    parts = {state.delta_emitter_set(l, DeltaPart::positive),
             state.delta_emitter_set(l, DeltaPart::negative)};
  const DeltaBooking booking = prepare_delta_booking(state, l);
  for (int s : state.sources(l).surfaces) state.copy_meshes_into_residual(s);

  const auto& receivers = state.prepared().receivers();
  const auto& weights = state.prepared().photopic_weights();
  const std::vector<double> ones(static_cast<std::size_t>(state.prepared().bands()), 1.0);
  // ΔIM is refined to the accuracy a full shot at `threshold` gives IM(l,R): relative to
  // IM(l,R)'s mean illuminance, not to ΔIM's own (signed, often crossing zero) values.
  std::vector<double> floors(receivers.size(), 0.0);
  for (std::size_t i = 0; i < receivers.size(); ++i)
    if (const InteractionMesh* m = state.mesh(l, receivers[i].surface_id);
        m && receivers[i].area_m2 > 0.0)
      floors[i] = std::abs(weighted_flux_lm(*m, ones, weights)) / receivers[i].area_m2;
  // IM(l,R) + the parts' ΔIM; null where no part reached R (IM(l,R) stays as it is).
  std::vector<std::unique_ptr<InteractionMesh>> sums(receivers.size());
  double delta_escaped_lm = 0.0;
  for (const EmitterSet& part : parts) {
    if (part.empty()) continue;
    double part_lm = 0.0;
    for (const auto& t : part.surfaces) part_lm += t->flux_lm;
    std::vector<ReceiverOutcome> outcomes = build_meshes(state, part, threshold, floors);
    const double raw_lm = outcomes_flux_lm(state, outcomes);
    const double escaped_lm = escaped_flux_lm(state, part, conservation.rays_per_leaf);
    layer.escaped_lm += escaped_lm;
    delta_escaped_lm += escaped_lm;
    double factor = 1.0;
    if (conservation.enabled && part_lm != 0.0) {
      EnergyConservation delta_conservation = conservation;
      delta_conservation.max_correction = conservation.max_delta_correction;
      factor =
          conserve_energy(state, part, part_lm, raw_lm, escaped_lm, delta_conservation, outcomes);
    }
    layer.raw_received_lm += raw_lm;
    layer.received_lm += factor * raw_lm;
    layer.abs_raw_received_lm += std::abs(raw_lm);
    tbb::parallel_for(std::size_t{0}, receivers.size(), [&](std::size_t i) {
      if (!outcomes[i].mesh) return;
      const InteractionMesh* base =
          sums[i] ? sums[i].get() : state.mesh(l, receivers[i].surface_id);
      sums[i] = base ? std::make_unique<InteractionMesh>(sum_meshes(*base, *outcomes[i].mesh))
                     : std::move(outcomes[i].mesh);
    });
  }
  // IM(l,R) is light, never negative: where a decrease (a shadow cast, a sun patch gone)
  // is interpolated on other vertices than the light it takes away, the sum can undershoot.
  for (std::size_t i = 0; i < receivers.size(); ++i)
    if (sums[i]) {
      sums[i]->clamp_to_non_negative();
      state.set_mesh(l, receivers[i].surface_id, std::move(sums[i]));
    }
  update_residues_after_shot(state, l);
  layer.shots += 1;
  layer.last_threshold = threshold;
  layer.sent_flux_lm += sent_lm;
  book_delta_shot(state, l, booking, sent_lm, delta_escaped_lm);
  return seconds_since(start);
}

bool layer_reaches(const ImState& state, int l, std::span<const int> surfaces, bool back_only) {
  const EmitterSet sources = state.emitter_set(l, true);
  if (sources.empty()) return false;
  for (int s : surfaces) {
    const ReceiverSurface& r = state.prepared().receivers()[static_cast<std::size_t>(s)];
    if (!r.active()) continue;
    // The culling a shot does before it builds IM(l,R) (a mesh exists exactly when something
    // passes it), on the front and, as a surface blocks from both sides, on the back.
    std::vector<Polygon> back = r.pieces;
    for (Polygon& p : back) std::reverse(p.begin(), p.end());
    // Then whether any light gets there (walls between rooms pass the culling): the layer's
    // illuminance at the vertices and the criterion's samples of an unrefined mesh.
    const auto reaches = [&](const Vec3& normal, const std::vector<Polygon>& pieces) {
      CullCounters cull;
      EmitterIlluminance source(sources, state.prepared().bands(), normal, pieces, r.surface_id,
                                state.prepared().rays(), state.prepared().visibility(),
                                state.gather(), cull, state.prepared().occluders());
      if (source.nothing_reaches()) return false;
      LitRecorder recorder(source);
      MeshBuildCounters counters;
      build_interaction_mesh(pieces, normal, recorder, state.prepared().refinement(1e9), counters);
      return recorder.lit;
    };
    if ((!back_only && reaches(r.normal, r.pieces)) || reaches(-r.normal, back)) return true;
  }
  return false;
}

void solve(ImState& state, const ShootingOptions& options) {
  const auto start = Clock::now();
  const SolverSettings& settings = state.prepared().settings();
  Stats& stats = state.stats();
  const double source_flux = state.prepared().total_source_flux_lm();
  auto ratio = [&] { return source_flux > 0.0 ? state.total_residue() / source_flux : 0.0; };
  const double target = options.target_ratio > 0.0
                            ? std::min(settings.convergence, options.target_ratio)
                            : settings.convergence;

  // A solve continues the iteration count of earlier ones (propagation after a change).
  int iteration = stats.iterations;
  const int first_iteration = iteration;
  double previous_ratio = 1.0;
  auto report = [&](const std::string& phase, int l, double threshold, double shot_s) {
    stats.iterations = iteration;
    stats.convergence_ratio = ratio();
    if (options.progress) {
      ProgressEvent e;
      e.phase = phase;
      e.layer = state.prepared().scene().layers[static_cast<std::size_t>(l)].name;
      e.iteration = iteration;
      e.residue_ratio = stats.convergence_ratio;
      e.threshold = threshold;
      e.elapsed_s = seconds_since(start);
      e.shot_s = shot_s;
      // Remaining iterations from the last step's rate of decrease (log-linear).
      const double r = stats.convergence_ratio;
      if (r > target && previous_ratio > r && r > 0.0) {
        const double steps = std::log(target / r) / std::log(r / previous_ratio);
        e.estimate_s = steps * e.elapsed_s / std::max(1, iteration - first_iteration);
      }
      options.progress(e);
    }
    previous_ratio = stats.convergence_ratio;
    if (options.on_step && options.every > 0 && iteration % options.every == 0)
      options.on_step(iteration);
  };

  double best_ratio = 1e300;
  int since_best = 0;
  double schedule = options.multigrid
                        ? std::max(settings.relative_error, options.coarsest_threshold)
                        : settings.relative_error;
  stats.stop_reason = source_flux > 0.0 ? "converged" : "no_sources";
  while (source_flux > 0.0 && ratio() >= target) {
    if (iteration - first_iteration >= settings.max_iterations) {
      stats.stop_reason = "max_iterations";
      break;
    }
    const int l = pick_layer(state);
    if (l < 0) break;
    const LayerRecord& layer = state.layer(l);
    const LayerSources& sources = state.sources(l);
    // Sources (direct light) always shoot at the requested threshold.
    schedule = std::min(schedule, multigrid_threshold(ratio(), settings, options));
    const double threshold =
        !layer.sources_shot && sources.source_flux_lm > 0.0 ? settings.relative_error : schedule;
    // A change's propagation: layers already at the final threshold send only the change.
    const bool delta = options.delta_shots && layer.shots > 0 && !sources.surfaces.empty() &&
                       sources.natural == NaturalPart::none &&
                       (layer.sources_shot || sources.source_flux_lm <= 0.0) &&
                       layer.last_threshold <= settings.relative_error * (1.0 + 1e-9);
    ++iteration;
    const double shot_s = delta ? shoot_layer_delta(state, l, settings.relative_error)
                                : shoot_layer(state, l, threshold);
    if (delta) ++stats.delta_shots;
    report(delta ? "delta" : "shoot", l, delta ? settings.relative_error : threshold, shot_s);
    const double now = ratio();
    if (now < 0.98 * best_ratio) {
      best_ratio = now;
      since_best = 0;
    } else if (++since_best >= options.stall_iterations) {
      if (schedule <= settings.relative_error * (1.0 + 1e-9)) {
        stats.stop_reason = "stalled";
        break;
      }
      schedule = std::max(settings.relative_error, 0.7 * schedule);
      since_best = 0;
    }
  }
  if (options.final_sweep) {
    // Meshes from coarse early shots are recomputed once at the final threshold, largest
    // senders first.
    std::vector<int> coarse;
    for (std::size_t l = 0; l < state.layer_count(); ++l)
      if (state.layer(static_cast<int>(l)).shots > 0 &&
          state.layer(static_cast<int>(l)).last_threshold > settings.relative_error * (1.0 + 1e-9))
        coarse.push_back(static_cast<int>(l));
    std::sort(coarse.begin(), coarse.end(), [&](int a, int b) {
      return state.layer(a).sent_flux_lm > state.layer(b).sent_flux_lm;
    });
    for (int l : coarse) {
      if (iteration - first_iteration >= settings.max_iterations) break;
      ++iteration;
      const double shot_s = shoot_layer(state, l, settings.relative_error);
      report("final", l, settings.relative_error, shot_s);
    }
  }
  stats.iterations = iteration;
  stats.convergence_ratio = ratio();
  stats.wall_s["solve"] += seconds_since(start);
  update_mesh_stats(state);
  update_energy_stats(state);
  if (options.on_step && (options.every <= 0 || iteration % options.every != 0))
    options.on_step(iteration);
}

void update_mesh_stats(ImState& state) {
  Stats& stats = state.stats();
  stats.patches = stats.leaf_patches = stats.sample_points = stats.interaction_meshes = 0;
  stats.per_layer.clear();
  stats.memory_bytes.patches = stats.memory_bytes.samples = stats.memory_bytes.meshes = 0;
  stats.memory_bytes.sky_views =
      state.sky_views() != nullptr ? state.sky_views()->memory_bytes() : 0;
  for (std::size_t layer = 0; layer < state.layer_count(); ++layer)
    for (const ReceiverSurface& r : state.prepared().receivers()) {
      for (const InteractionMesh* m :
           {state.mesh(static_cast<int>(layer), r.surface_id),
            state.residual_mesh(static_cast<int>(layer), r.surface_id)}) {
        if (m == nullptr) continue;
        stats.memory_bytes.patches += m->patch_bytes() + m->vertex_bytes();
        stats.memory_bytes.meshes += sizeof(InteractionMesh);
      }
      const InteractionMesh* m = state.mesh(static_cast<int>(layer), r.surface_id);
      if (m == nullptr) continue;
      auto& per = stats.per_layer[state.prepared().scene().layers[layer].name];
      per["shots"] = state.layer(static_cast<int>(layer)).shots;
      per["source_flux_lm"] =
          state.sources(static_cast<int>(layer)).source_flux_lm;  // its own emission
      per["patches"] += static_cast<double>(m->nodes().size());
      per["leaf_patches"] += static_cast<double>(m->leaf_count());
      per["sample_points"] += static_cast<double>(m->sample_points());
      ++stats.interaction_meshes;
      stats.patches += m->nodes().size();
      stats.leaf_patches += m->leaf_count();
      stats.sample_points += m->sample_points();
    }
  // Extra samples are not kept after the criterion has used them (paper: only vertices).
  stats.memory_bytes.samples = 0;
}

void update_energy_stats(ImState& state) {
  Stats& stats = state.stats();
  auto& energy = stats.energy_lm;
  energy.clear();
  const EnergyTerms t = energy_terms(state);
  energy["emitted"] = t.emitted_lm;
  energy["absorbed"] = t.absorbed_lm;
  energy["escaped"] = t.escaped_lm;
  energy["unshot"] = t.unshot_lm;
  energy["overshot"] = t.overshot_lm;
  energy["residue"] = state.total_residue();
  energy["balance_error"] =
      t.emitted_lm - t.absorbed_lm - t.escaped_lm - t.unshot_lm + t.overshot_lm;
  // How far the meshes' flux is from what their shots delivered: their integration error.
  double integration = 0.0;
  for (std::size_t l = 0; l < state.layer_count(); ++l)
    if (state.layer(static_cast<int>(l)).shots > 0)
      integration = std::max(integration, std::abs(state.layer(static_cast<int>(l)).booking - 1.0));
  energy["integration_error_max_percent"] = 100.0 * integration;
  for (std::size_t l = 0; l < state.layer_count(); ++l)
    if (!state.sources(static_cast<int>(l)).surfaces.empty())
      energy["absorbed_" + state.prepared().scene().layers[l].name] = t.absorbed_by_layer_lm[l];
}

}  // namespace imrad
