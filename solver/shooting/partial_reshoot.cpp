#include "solver/shooting/partial_reshoot.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "solver/mesh/mesh_sum.hpp"
#include "solver/shooting/energy_ledger.hpp"
#include "solver/shooting/residues.hpp"
#include "solver/shooting/shot_meshes.hpp"

namespace imrad {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool all_zero(const InteractionMesh& mesh) {
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    for (float x : mesh.vertex_values(static_cast<std::int32_t>(v)))
      if (x != 0.0F) return false;
  return true;
}

struct LastShot {
  EmitterSet sent;    // what the layer sent at its latest shot
  EmitterSet scaled;  // that at the scale of its meshes
};

// What the layer sent at its latest shot, at the scale EnergyConservation gave its meshes
// (direct light is never rescaled): patches recomputed from it and those kept are of one shot.
LastShot last_shot_at_mesh_scale(const ImState& state, int l,
                                 const EnergyConservation& conservation) {
  LastShot out{state.last_shot_emitter_set(l), {}};
  const double scale =
      direct_light(out.sent) ? 1.0 : state.layer(l).kernel_scale(conservation.max_correction);
  if (scale == 0.0)
    throw std::logic_error("partial re-shoot: the scale of the layer's meshes is unknown");
  out.scaled = out.sent;
  if (scale != 1.0)
    for (auto& t : out.scaled.surfaces) {
      auto scaled = std::make_shared<EmitterSurfaceTree>(*t);
      scale_exitance(*scaled, scale);
      t = std::move(scaled);
    }
  return out;
}

// Reflected light: what the receivers got, kept and recomputed, is balanced again against
// what was sent and what escapes now, as a whole shot is (the kernels' loss depends on the
// geometry: measured, a whole re-shoot of the office's walls after the table went rescaled
// by 1.028 where their meshes had 1.019); every IM(l,·) takes the factor. Then res(l,R) where
// IM(l,R) changed.
void balance_and_refresh(ImState& state, int l, const EmitterSet& last_shot,
                         const std::vector<char>& changed, const EnergyConservation& conservation) {
  LayerRecord& layer = state.layer(l);
  const auto& receivers = state.prepared().receivers();
  double factor = 1.0;
  layer.escaped_lm = escaped_flux_lm(state, last_shot, conservation.rays_per_leaf);
  if (conservation.enabled && !direct_light(last_shot)) {
    double sent_lm = 0.0;
    for (const auto& t : last_shot.surfaces) sent_lm += t->flux_lm;
    if (sent_lm > 0.0)
      factor = balance_factor(state, last_shot, sent_lm, received_flux_lm(state, l),
                              layer.escaped_lm, conservation);
  }
  if (factor != 1.0) {
    for (const ReceiverSurface& r : receivers)
      if (InteractionMesh* m = state.mesh_for_update(l, r.surface_id))
        m->scale(std::vector<double>(static_cast<std::size_t>(state.prepared().bands()), factor));
    layer.received_lm *= factor;  // the meshes' scale is now factor times what it was
  }
  const auto& weights = state.prepared().photopic_weights();
  tbb::parallel_for(std::size_t{0}, receivers.size(), [&](std::size_t i) {
    if (!changed[i] && factor == 1.0) return;
    const ReceiverSurface& r = receivers[i];
    state.set_residue(
        l, r.surface_id,
        residual_flux(state.mesh(l, r.surface_id), state.residual_mesh(l, r.surface_id), r, weights)
            .absolute_lm);
  });
  if (state.sources(l).natural != NaturalPart::none) {
    layer.sent_flux_lm = received_flux_lm(state, l);
    state.scene_for_change().layer(l).source_flux_lm = layer.sent_flux_lm;
  }
  double sent_lm = 0.0;
  for (const LuminaireEmitter* e : last_shot.luminaires)
    sent_lm += e->luminaire.distribution.total_flux_lm();
  for (const auto& t : last_shot.surfaces) sent_lm += t->flux_lm;
  book_shot(state, l, sent_lm, layer.escaped_lm);
}

}  // namespace

double reshoot_receivers(ImState& state, int l, const std::vector<char>& flagged,
                         const std::function<bool(std::size_t receiver, const Polygon&)>& unchanged,
                         const EnergyConservation& conservation) {
  const auto start = Clock::now();
  const LastShot last = last_shot_at_mesh_scale(state, l, conservation);
  const auto& receivers = state.prepared().receivers();
  const Rebuild rebuild{l, unchanged};
  // At the final threshold, as a whole re-shoot of a change is.
  std::vector<ReceiverOutcome> outcomes = build_meshes(
      state, last.scaled, state.prepared().settings().relative_error, {}, flagged, &rebuild);
  for (std::size_t i = 0; i < receivers.size(); ++i)
    if (flagged[i]) state.set_mesh(l, receivers[i].surface_id, std::move(outcomes[i].mesh));
  balance_and_refresh(state, l, last.sent, flagged, conservation);
  return seconds_since(start);
}

double reshoot_difference(ImState& state, int l, const std::vector<char>& flagged,
                          std::span<const ObjectChange> changes, const std::vector<char>& whole,
                          const EnergyConservation& conservation) {
  const auto start = Clock::now();
  if (state.sources(l).natural != NaturalPart::none)
    throw std::logic_error(
        "reshoot_difference: natural light goes through its kept sky views (reshoot_receivers)");
  const LastShot last = last_shot_at_mesh_scale(state, l, conservation);
  const auto& receivers = state.prepared().receivers();
  const double threshold = state.prepared().settings().relative_error;
  const std::vector<double> ones(static_cast<std::size_t>(state.prepared().bands()), 1.0);
  // ΔIM is refined to the accuracy a whole shot gives IM(l,R), relative to IM(l,R)'s mean
  // illuminance (as a delta shot's), not to ΔIM's own values.
  std::vector<double> floors(receivers.size(), 0.0);
  std::vector<char> differential(receivers.size(), 0);
  for (std::size_t i = 0; i < receivers.size(); ++i) {
    const bool built_whole = !whole.empty() && whole[i];
    differential[i] = flagged[i] && !built_whole ? 1 : 0;
    if (const InteractionMesh* m = state.mesh(l, receivers[i].surface_id);
        m && receivers[i].area_m2 > 0.0)
      floors[i] = std::abs(weighted_flux_lm(*m, ones, state.prepared().photopic_weights())) /
                  receivers[i].area_m2;
  }
  std::vector<std::unique_ptr<InteractionMesh>> sums(receivers.size());
  for (const ObjectChange& change : changes) {
    const ObjectShadowCaster rays(*change.object, *change.rest, change.boxes);
    const ThroughObject through{&rays, change.rest_occluders};
    std::vector<ReceiverOutcome> outcomes =
        build_meshes(state, last.scaled, threshold, floors, differential, nullptr, &through);
    tbb::parallel_for(std::size_t{0}, receivers.size(), [&](std::size_t i) {
      // No light through the object: IM(l,R) stays (and none is made where there was none).
      if (!outcomes[i].mesh || all_zero(*outcomes[i].mesh)) return;
      if (change.sign != 1.0)
        outcomes[i].mesh->scale(std::vector<double>(ones.size(), change.sign));
      const InteractionMesh* base =
          sums[i] ? sums[i].get() : state.mesh(l, receivers[i].surface_id);
      sums[i] = base ? std::make_unique<InteractionMesh>(sum_meshes(*base, *outcomes[i].mesh))
                     : std::move(outcomes[i].mesh);
    });
  }
  if (!whole.empty()) {
    std::vector<ReceiverOutcome> outcomes = build_meshes(state, last.scaled, threshold, {}, whole);
    for (std::size_t i = 0; i < receivers.size(); ++i)
      if (whole[i]) sums[i] = std::move(outcomes[i].mesh);
  }
  // Light taken away from an interpolated value can undershoot where it is all gone.
  const bool subtracted = std::any_of(changes.begin(), changes.end(),
                                      [](const ObjectChange& c) { return c.sign < 0.0; });
  if (subtracted)
    for (auto& m : sums)
      if (m) m->clamp_to_non_negative();
  std::vector<char> changed(receivers.size(), 0);
  for (std::size_t i = 0; i < receivers.size(); ++i)
    if (sums[i] || (!whole.empty() && whole[i])) {
      state.set_mesh(l, receivers[i].surface_id, std::move(sums[i]));
      changed[i] = 1;
    }
  balance_and_refresh(state, l, last.sent, changed, conservation);
  return seconds_since(start);
}

}  // namespace imrad
