#include "solver/shooting/energy_ledger.hpp"

#include "solver/shooting/residues.hpp"

namespace imrad {
namespace {

std::vector<double> ones(const ImState& state) {
  return std::vector<double>(static_cast<std::size_t>(state.prepared().bands()), 1.0);
}

// What the meshes of layer l hold (photometric lm).
double mesh_flux_lm(const ImState& state, int l) {
  const auto& weights = state.prepared().photopic_weights();
  const std::vector<double> all = ones(state);
  double lm = 0.0;
  for (const ReceiverSurface& r : state.prepared().receivers())
    if (const InteractionMesh* m = state.mesh(l, r.surface_id); m && r.active())
      lm += weighted_flux_lm(*m, all, weights);
  return lm;
}

// Layer l's own sources plus the booked reflected flux of its surfaces, ρ Σ RM(·,R).
double booked_sent_lm(const ImState& state, int l) {
  const auto& weights = state.prepared().photopic_weights();
  double lm = state.sources(l).source_flux_lm;
  for (int s : state.sources(l).surfaces) {
    const ReceiverSurface& r = state.prepared().receivers()[static_cast<std::size_t>(s)];
    if (!r.active() || !r.reflects()) continue;
    for (std::size_t e = 0; e < state.layer_count(); ++e)
      if (const InteractionMesh* rm = state.residual_mesh(static_cast<int>(e), s))
        lm += state.residual_booking(static_cast<int>(e), s) *
              weighted_flux_lm(*rm, r.reflectance, weights);
  }
  return lm;
}

}  // namespace

void book_shot(ImState& state, int l, double sent_lm, double escaped_lm) {
  LayerRecord& layer = state.layer(l);
  const double received = mesh_flux_lm(state, l);
  if (state.sources(l).natural != NaturalPart::none) {
    // Natural light's flux is defined as what the surfaces received of it.
    layer.booked_sent_lm = received;
    layer.booked_escaped_lm = 0.0;
    layer.booking = 1.0;
    return;
  }
  layer.booked_sent_lm = booked_sent_lm(state, l);
  layer.booked_escaped_lm = sent_lm > 0.0 ? escaped_lm * layer.booked_sent_lm / sent_lm : 0.0;
  layer.booking =
      received > 0.0 ? (layer.booked_sent_lm - layer.booked_escaped_lm) / received : 1.0;
}

DeltaBooking prepare_delta_booking(const ImState& state, int l) {
  const auto& weights = state.prepared().photopic_weights();
  DeltaBooking d;
  d.received_booked_lm = state.layer(l).booking * mesh_flux_lm(state, l);
  for (int s : state.sources(l).surfaces) {
    const ReceiverSurface& r = state.prepared().receivers()[static_cast<std::size_t>(s)];
    if (!r.active() || !r.reflects()) continue;
    for (std::size_t e = 0; e < state.layer_count(); ++e) {
      const int ei = static_cast<int>(e);
      if (const InteractionMesh* m = state.mesh(ei, s))
        d.sent_booked_lm += state.layer(ei).booking * weighted_flux_lm(*m, r.reflectance, weights);
      if (const InteractionMesh* rm = state.residual_mesh(ei, s))
        d.sent_booked_lm -=
            state.residual_booking(ei, s) * weighted_flux_lm(*rm, r.reflectance, weights);
    }
  }
  return d;
}

void book_delta_shot(ImState& state, int l, const DeltaBooking& before, double sent_lm,
                     double escaped_lm) {
  LayerRecord& layer = state.layer(l);
  const double escaped_booked = sent_lm != 0.0 ? escaped_lm * before.sent_booked_lm / sent_lm : 0.0;
  layer.booked_sent_lm += before.sent_booked_lm;
  layer.booked_escaped_lm += escaped_booked;
  const double received = mesh_flux_lm(state, l);
  layer.booking =
      received > 0.0
          ? (before.received_booked_lm + before.sent_booked_lm - escaped_booked) / received
          : 1.0;
}

EnergyTerms energy_terms(const ImState& state) {
  const auto& weights = state.prepared().photopic_weights();
  EnergyTerms t;
  t.absorbed_by_layer_lm.assign(state.layer_count(), 0.0);
  for (std::size_t l = 0; l < state.layer_count(); ++l) {
    const LayerRecord& layer = state.layer(static_cast<int>(l));
    if (layer.sources_shot) t.emitted_lm += state.sources(static_cast<int>(l)).source_flux_lm;
    t.escaped_lm += layer.booked_escaped_lm;
  }
  for (const ReceiverSurface& r : state.prepared().receivers()) {
    if (!r.active()) continue;
    std::vector<double> absorptance(r.reflectance.size());
    for (std::size_t b = 0; b < absorptance.size(); ++b) absorptance[b] = 1.0 - r.reflectance[b];
    double pending = 0.0;  // what this surface reflects now beyond what it has shot
    for (std::size_t e = 0; e < state.layer_count(); ++e) {
      const int ei = static_cast<int>(e);
      if (const InteractionMesh* m = state.mesh(ei, r.surface_id)) {
        const double booking = state.layer(ei).booking;
        const double absorbed = booking * weighted_flux_lm(*m, absorptance, weights);
        t.absorbed_lm += absorbed;
        t.absorbed_by_layer_lm[static_cast<std::size_t>(r.layer)] += absorbed;
        if (r.reflects()) pending += booking * weighted_flux_lm(*m, r.reflectance, weights);
      }
      if (const InteractionMesh* rm = state.residual_mesh(ei, r.surface_id); rm && r.reflects())
        pending -= state.residual_booking(ei, r.surface_id) *
                   weighted_flux_lm(*rm, r.reflectance, weights);
    }
    (pending >= 0.0 ? t.unshot_lm : t.overshot_lm) += std::abs(pending);
  }
  return t;
}

}  // namespace imrad
