#include "solver/shooting/shot_meshes.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "solver/shooting/covered_points.hpp"
#include "solver/shooting/escape_estimate.hpp"
#include "solver/shooting/residues.hpp"
#include "solver/shooting/sharp_shadows.hpp"

namespace imrad {
namespace {

// 128² directions per luminaire: the escaped share of a room with windows to within ~0.5%.
constexpr int kLuminaireEscapeRaysPerAxis = 128;

}  // namespace

std::vector<ReceiverOutcome> build_meshes(ImState& state, const EmitterSet& sources,
                                          double threshold,
                                          const std::vector<double>& absolute_floor_lux,
                                          const std::vector<char>& only, const Rebuild* rebuild,
                                          const ThroughObject* through) {
  const auto& receivers = state.prepared().receivers();
  RefinementSettings shared_refinement = state.prepared().refinement(threshold);
  // The direct light of luminous surfaces has penumbrae: refined by penumbra refinement.
  if (std::any_of(sources.surfaces.begin(), sources.surfaces.end(),
                  [](const auto& tree) { return tree->luminous; }))
    shared_refinement.fine_levels = RefinementSettings::kAreaSourceFineLevels;
  // A point luminaire's and the sun's meshes also split along their shadow lines; not the
  // light through an object alone (a correction, summed onto a mesh that has them).
  const SharpShadows sharp =
      through ? SharpShadows({}, state.prepared()) : SharpShadows(sources, state.prepared());
  std::vector<ReceiverOutcome> outcomes(receivers.size());
  tbb::parallel_for(std::size_t{0}, receivers.size(), [&](std::size_t i) {
    const ReceiverSurface& r = receivers[i];
    ReceiverOutcome& out = outcomes[i];
    if (!r.active() || sources.empty() || (!only.empty() && !only[i])) return;
    // What an object changes: its own visibility and culling, emitter nodes skipped where no
    // segment meets its boxes.
    EmitterIlluminance source(
        sources, state.prepared().bands(), r.normal, r.pieces, r.surface_id,
        through ? static_cast<const RayCaster&>(*through->rays) : state.prepared().rays(),
        state.prepared().visibility(), state.gather(), out.cull,
        through ? through->occluders : state.prepared().occluders());
    if (through) source.only_through(*through->rays);
    if (source.nothing_reaches()) return;
    RefinementSettings refinement = shared_refinement;
    if (!absolute_floor_lux.empty()) refinement.absolute_floor_lux = absolute_floor_lux[i];
    // Where a face drawn over this one hides it, it receives nothing.
    CoveredPointsIlluminance covered(source, r.covered_by, r.normal,
                                     2.0 * state.prepared().coplanar_tolerance_m());
    PointIlluminance& lit = r.covered_by.empty() ? static_cast<PointIlluminance&>(source)
                                                 : static_cast<PointIlluminance&>(covered);
    const DiscontinuityLines lines = sharp.lines_on(r);
    const InteractionMesh* old = rebuild ? state.mesh(rebuild->layer, r.surface_id) : nullptr;
    if (old != nullptr && rebuild->unchanged) {
      const std::function<bool(const Polygon&)> unchanged = [&](const Polygon& p) {
        return rebuild->unchanged(i, p);
      };
      out.mesh = std::make_unique<InteractionMesh>(rebuild_interaction_mesh(
          *old, r.pieces, r.normal, lit, refinement, out.build, unchanged, &lines));
    } else {
      out.mesh = std::make_unique<InteractionMesh>(
          build_interaction_mesh(r.pieces, r.normal, lit, refinement, out.build, &lines));
    }
    out.rays = source.shadow_rays();
  });
  Stats& stats = state.stats();
  stats.rays_cast += sharp.rays_cast();
  for (const ReceiverOutcome& out : outcomes) {
    stats.skipped.culled_pairs += out.cull.culled_pairs;
    stats.skipped.receivers_facing_away += out.cull.facing_away;
    stats.skipped.natural_light_pairs += out.cull.natural_light;
    stats.illuminance_evaluations += out.build.evaluations;
    stats.rays_cast += out.rays;
  }
  return outcomes;
}

void update_residues_after_shot(ImState& state, int l) {
  const auto& receivers = state.prepared().receivers();
  const auto& weights = state.prepared().photopic_weights();
  tbb::parallel_for(std::size_t{0}, receivers.size(), [&](std::size_t i) {
    const ReceiverSurface& r = receivers[i];
    const int s = r.surface_id;
    if (r.layer == l) {
      for (std::size_t e = 0; e < state.layer_count(); ++e) {
        const int ei = static_cast<int>(e);
        state.set_residue(
            ei, s,
            residual_flux(state.mesh(ei, s), state.residual_mesh(ei, s), r, weights).absolute_lm);
      }
    } else {
      state.set_residue(
          l, s, residual_flux(state.mesh(l, s), state.residual_mesh(l, s), r, weights).absolute_lm);
    }
  });
}

double outcomes_flux_lm(const ImState& state, const std::vector<ReceiverOutcome>& outcomes) {
  const std::vector<double> ones(static_cast<std::size_t>(state.prepared().bands()), 1.0);
  double received = 0.0;
  for (const ReceiverOutcome& out : outcomes)
    if (out.mesh)
      received += weighted_flux_lm(*out.mesh, ones, state.prepared().photopic_weights());
  return received;
}

double escaped_flux_lm(ImState& state, const EmitterSet& sources, int rays_per_leaf) {
  if (sources.natural.part != NaturalPart::none) return 0.0;
  const double epsilon = state.prepared().visibility().ray_epsilon_m;
  const double far = 100.0 * state.prepared().scene_diameter_m();
  std::vector<EscapeEstimate> escapes(sources.surfaces.size() + sources.luminaires.size());
  tbb::parallel_for(std::size_t{0}, escapes.size(), [&](std::size_t k) {
    const auto& rays = state.prepared().rays();
    escapes[k] = k < sources.surfaces.size()
                     ? estimate_escape(*sources.surfaces[k], rays, epsilon, far, rays_per_leaf)
                     : estimate_escape(sources.luminaires[k - sources.surfaces.size()]->luminaire,
                                       rays, epsilon, far, kLuminaireEscapeRaysPerAxis);
  });
  double escaped = 0.0;
  for (const EscapeEstimate& e : escapes) {
    escaped += e.escaped_lm;
    state.stats().rays_cast += e.rays;
  }
  return escaped;
}

double balance_factor(ImState& state, const EmitterSet& sources, double sent_lm, double received_lm,
                      double escaped, const EnergyConservation& conservation) {
  double sent_abs = 0.0;
  for (const auto& t : sources.surfaces) sent_abs += t->abs_flux_lm;
  auto& energy = state.stats().energy_lm;
  if (std::abs(sent_lm) < 0.5 * sent_abs || received_lm * sent_lm <= 0.0) {
    energy["renormalisations_refused"] += 1.0;
    return 1.0;
  }
  const double factor = (sent_lm - escaped) / received_lm;
  if (std::abs(factor - 1.0) > conservation.max_correction) {
    energy["renormalisations_refused"] += 1.0;
    return 1.0;
  }
  energy["renormalisation_max_percent"] =
      std::max(energy["renormalisation_max_percent"], 100.0 * std::abs(factor - 1.0));
  return factor;
}

double conserve_energy(ImState& state, const EmitterSet& sources, double sent_lm,
                       double received_lm, double escaped_lm,
                       const EnergyConservation& conservation,
                       std::vector<ReceiverOutcome>& outcomes) {
  const double factor =
      balance_factor(state, sources, sent_lm, received_lm, escaped_lm, conservation);
  if (factor != 1.0)
    for (ReceiverOutcome& out : outcomes)
      if (out.mesh)
        out.mesh->scale(
            std::vector<double>(static_cast<std::size_t>(state.prepared().bands()), factor));
  return factor;
}

bool direct_light(const EmitterSet& sources) {
  bool direct = !sources.luminaires.empty() || sources.natural.part != NaturalPart::none;
  for (const auto& t : sources.surfaces) direct = direct || t->luminous;
  return direct;
}

double received_flux_lm(const ImState& state, int l) {
  const std::vector<double> ones(static_cast<std::size_t>(state.prepared().bands()), 1.0);
  double received = 0.0;
  for (const ReceiverSurface& r : state.prepared().receivers())
    if (const InteractionMesh* m = state.mesh(l, r.surface_id))
      received += weighted_flux_lm(*m, ones, state.prepared().photopic_weights());
  return received;
}

}  // namespace imrad
