#include "solver/shooting/im_state.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "solver/shooting/direct_emitters.hpp"

namespace imrad {

ImState::ImState(const Scene& scene, const SolverSettings& settings)
    : prepared_(scene, settings),
      gather_(GatherSettings::for_relative_error(settings.relative_error)) {
  prepared_.report(stats_);
  layers_.resize(prepared_.layer_count());
  resize_tables(0, 0);
}

void ImState::resize_tables(std::size_t old_layers, std::size_t old_surfaces) {
  // Grow the (layer × surface) tables: new rows for new layers, new columns for new surfaces.
  const std::size_t surfaces = prepared_.receivers().size();
  std::vector<double> residues(layers_.size() * surfaces, 0.0);
  std::vector<double> bookings(layers_.size() * surfaces, 1.0);
  for (std::size_t l = 0; l < old_layers; ++l)
    for (std::size_t s = 0; s < old_surfaces; ++s) {
      residues[l * surfaces + s] = residues_[l * old_surfaces + s];
      bookings[l * surfaces + s] = residual_booking_[l * old_surfaces + s];
    }
  residues_ = std::move(residues);
  residual_booking_ = std::move(bookings);
  meshes_.resize(layers_.size());
  residual_.resize(layers_.size());
  for (auto& per_layer : meshes_) per_layer.resize(surfaces);
  for (auto& per_layer : residual_) per_layer.resize(surfaces);
}

void ImState::set_keep_sky_views(bool keep) {
  if (!keep)
    sky_views_.reset();
  else if (!sky_views_)
    sky_views_ = std::make_unique<SkyViewCache>();
}

void ImState::set_sky(const SkySpec& spec) {
  for (std::size_t l = 0; l < layers_.size(); ++l)
    if (prepared_.layer(static_cast<int>(l)).natural != NaturalPart::none)
      layers_[l].sources_shot = false;
  prepared_.set_sky(spec);
  prepared_.report(stats_);
}

void ImState::rebuild_ray_caster() {
  prepared_.rebuild_ray_caster();
  prepared_.report(stats_);
}

std::vector<int> ImState::add_surfaces(const std::vector<InputSurface>& surfaces,
                                       const std::vector<Layer>& layer_table,
                                       const std::vector<Material>& material_table) {
  const std::size_t old_surfaces = prepared_.receivers().size();
  const std::size_t old_layers = layers_.size();
  std::vector<int> ids = prepared_.add_surfaces(surfaces, layer_table, material_table);
  layers_.resize(prepared_.layer_count());
  for (int id : ids) {
    const ReceiverSurface& r = prepared_.receivers()[static_cast<std::size_t>(id)];
    // A new emitter's own light is still to be shot.
    if (!r.portal && r.emits()) layers_[static_cast<std::size_t>(r.layer)].sources_shot = false;
  }
  resize_tables(old_layers, old_surfaces);
  prepared_.report(stats_);
  return ids;
}

void ImState::remove_layer(int l) {
  for (int s : prepared_.layer(l).surfaces)
    for (std::size_t e = 0; e < layers_.size(); ++e) {
      at(meshes_, static_cast<int>(e), s).reset();
      at(residual_, static_cast<int>(e), s).reset();
      set_residue(static_cast<int>(e), s, 0.0);
    }
  for (std::size_t s = 0; s < prepared_.receivers().size(); ++s) {
    at(meshes_, l, static_cast<int>(s)).reset();
    // RM(l,R) stays: what R shot of l's light is now unbalanced, and R's layer re-shoots.
  }
  LayerRecord& layer = this->layer(l);
  layer.sent_flux_lm = 0.0;
  layer.escaped_lm = 0.0;
  layer.booked_sent_lm = 0.0;
  layer.booked_escaped_lm = 0.0;
  layer.raw_received_lm = 0.0;
  layer.received_lm = 0.0;
  layer.abs_raw_received_lm = 0.0;
  prepared_.remove_layer(l);
  prepared_.report(stats_);
}

std::vector<const InteractionMesh*> ImState::incoming_meshes(int surface) const {
  std::vector<const InteractionMesh*> out;
  for (std::size_t l = 0; l < layers_.size(); ++l)
    out.push_back(mesh(static_cast<int>(l), surface));
  return out;
}

EmitterSet ImState::emitter_set(int l, bool with_reflection) const {
  return emitter_set_from(l, with_reflection, meshes_);
}

EmitterSet ImState::last_shot_emitter_set(int l) const {
  return emitter_set_from(l, true, residual_);
}

EmitterSet ImState::emitter_set_from(int l, bool with_reflection, const MeshGrid& reflected) const {
  const LayerSources& layer = prepared_.layer(l);
  const std::vector<ReceiverSurface>& receivers = prepared_.receivers();
  EmitterSet set = source_emitters(prepared_, l, sky_views_.get());
  std::vector<std::shared_ptr<const EmitterSurfaceTree>> trees(layer.surfaces.size());
  tbb::parallel_for(std::size_t{0}, layer.surfaces.size(), [&](std::size_t k) {
    const ReceiverSurface& r = receivers[static_cast<std::size_t>(layer.surfaces[k])];
    if (r.removed) return;
    if (with_reflection && surface_solution_ && &reflected == &meshes_) {
      trees[k] = surface_solution_->emitter_tree(r.surface_id);
      return;
    }
    const bool reflecting = with_reflection && r.reflects();
    if (!reflecting && !r.emits()) return;
    std::vector<const InteractionMesh*> incoming;
    if (reflecting)
      for (std::size_t e = 0; e < layers_.size(); ++e)
        incoming.push_back(at(reflected, static_cast<int>(e), r.surface_id).get());
    auto tree = std::make_shared<EmitterSurfaceTree>(
        build_emitter_tree(r.surface_id, r.normal, r.pieces, incoming, r.reflectance,
                           r.exitance_lm_m2, prepared_.photopic_weights()));
    if (tree->flux_lm > 0.0) trees[k] = std::move(tree);
  });
  for (auto& t : trees)
    if (t) set.surfaces.push_back(std::move(t));
  return set;
}

EmitterSet ImState::delta_emitter_set(int l, DeltaPart part) const {
  const LayerSources& layer = prepared_.layer(l);
  const std::vector<ReceiverSurface>& receivers = prepared_.receivers();
  EmitterSet set;
  std::vector<std::shared_ptr<const EmitterSurfaceTree>> trees(layer.surfaces.size());
  tbb::parallel_for(std::size_t{0}, layer.surfaces.size(), [&](std::size_t k) {
    const ReceiverSurface& r = receivers[static_cast<std::size_t>(layer.surfaces[k])];
    if (r.removed || !r.reflects()) return;
    // Only the layers whose light on R changed (res(E,R) > 0): the others cancel.
    std::vector<const InteractionMesh*> incoming, residual;
    for (std::size_t e = 0; e < layers_.size(); ++e) {
      if (!(residue(static_cast<int>(e), r.surface_id) > 0.0)) continue;
      incoming.push_back(mesh(static_cast<int>(e), r.surface_id));
      residual.push_back(residual_mesh(static_cast<int>(e), r.surface_id));
    }
    if (incoming.empty()) return;
    auto tree = std::make_shared<EmitterSurfaceTree>(
        build_emitter_delta_tree(r.surface_id, r.normal, r.pieces, incoming, residual,
                                 r.reflectance, prepared_.photopic_weights(), part));
    if (tree->abs_flux_lm > 0.0) trees[k] = std::move(tree);
  });
  for (auto& t : trees)
    if (t) set.surfaces.push_back(std::move(t));
  return set;
}

void ImState::copy_meshes_into_residual(int surface) {
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const InteractionMesh* m = mesh(static_cast<int>(l), surface);
    at(residual_, static_cast<int>(l), surface) =
        m ? std::make_unique<InteractionMesh>(*m) : nullptr;
    residual_booking_[idx(static_cast<int>(l), surface)] = layers_[l].booking;
  }
}

double ImState::layer_residue(int l) const {
  const LayerRecord& layer = this->layer(l);
  double res = layer.sources_shot ? 0.0 : prepared_.layer(l).source_flux_lm;
  for (int s : prepared_.layer(l).surfaces)
    for (std::size_t e = 0; e < layers_.size(); ++e) res += residue(static_cast<int>(e), s);
  return res;
}

double ImState::total_residue() const {
  double res = 0.0;
  for (std::size_t l = 0; l < layers_.size(); ++l) res += layer_residue(static_cast<int>(l));
  return res;
}

}  // namespace imrad
