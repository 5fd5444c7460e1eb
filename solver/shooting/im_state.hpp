#pragma once
// The IM state: the prepared scene and, on it, IM(E,R) and RM(E,R) for every layer E and
// surface R, the residues res(E,R) (paper §2.3), what the shooting loop knows of each layer,
// the receivers' sky views kept for changes, and the run's stats.
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "solver/mesh/mesh_builder.hpp"
#include "solver/prepared/prepared_scene.hpp"
#include "solver/progress.hpp"
#include "solver/raycast/ray_caster.hpp"
#include "solver/scene/scene.hpp"
#include "solver/shooting/emitter_sources.hpp"
#include "solver/shooting/surface_solution.hpp"
#include "solver/stats.hpp"

namespace imrad {

// What the shooting loop knows of a layer.
struct LayerRecord {
  bool sources_shot = false;  // its own emission has been shot once
  int shots = 0;
  double last_threshold = 0.0;  // refinement threshold of its latest shot
  double sent_flux_lm = 0.0;    // flux it sent in its latest shot
  // What of that left the scene, measured by rays (escape_estimate.hpp; 0 for natural light,
  // whose sent flux is what the surfaces received), with the delta shots since.
  double escaped_lm = 0.0;
  // The energy ledger (energy_ledger.hpp): the flux the latest shot sent and lost as the
  // ledger counts them, and the factor each mesh IM(l,·) counts with.
  double booked_sent_lm = 0.0;
  double booked_escaped_lm = 0.0;
  double booking = 1.0;
  // What IM(l,·) received before and after EnergyConservation rescaled it (photometric lm,
  // signed), over its latest whole shot and the delta shots since, and Σ |before|: the ratio
  // is the scale of the meshes, applied to the patches a partial re-shoot recomputes.
  double raw_received_lm = 0.0;
  double received_lm = 0.0;
  double abs_raw_received_lm = 0.0;

  // received / raw; 1 before any shot; 0 when unknown: deltas of both signs that nearly
  // cancel (a ratio of differences), or a scale beyond what one shot's rescale allows.
  double kernel_scale(double max_rescale = 0.05) const {
    if (abs_raw_received_lm == 0.0) return 1.0;
    if (raw_received_lm < 0.5 * abs_raw_received_lm) return 0.0;
    const double scale = received_lm / raw_received_lm;
    return std::abs(scale - 1.0) <= 2.0 * max_rescale ? scale : 0.0;
  }
  // A change that scales IM(l,·) by `factor` (photometric) scales what it received and what
  // escaped of it.
  void scale_received(double factor) {
    escaped_lm *= factor;
    booked_sent_lm *= factor;
    booked_escaped_lm *= factor;
    raw_received_lm *= factor;
    received_lm *= factor;
    abs_raw_received_lm *= std::abs(factor);
  }
};

class ImState {
 public:
  // Prepares the scene (PreparedScene) and sets up empty meshes and residues on it.
  ImState(const Scene& scene, const SolverSettings& settings);

  const PreparedScene& prepared() const { return prepared_; }
  const GatherSettings& gather() const { return gather_; }
  // For comparisons and tests: another gather rule than the one the settings give.
  void set_gather(const GatherSettings& gather) { gather_ = gather; }

  std::size_t layer_count() const { return layers_.size(); }
  const LayerRecord& layer(int l) const { return layers_[static_cast<std::size_t>(l)]; }
  LayerRecord& layer(int l) { return layers_[static_cast<std::size_t>(l)]; }
  // The layer's surfaces and luminaires (the prepared scene's).
  const LayerSources& sources(int l) const { return prepared_.layer(l); }

  // The light layer `l` sends now: its luminaires and the emitter trees of its surfaces with
  // exitance ρ E + M from the current meshes. Built in parallel; `with_reflection` false gives
  // the luminous part only (direct light).
  EmitterSet emitter_set(int l, bool with_reflection) const;
  // What layer `l` sent at its latest shot: its luminaires, natural light and surfaces of
  // exitance ρ Σ RM(·,S) + M (RM(·,S) holds IM(·,S) as it was then). A receiver's IM(l,R)
  // recomputed from it is of the same shot as the IM(l,·) left alone.
  EmitterSet last_shot_emitter_set(int l) const;
  // What layer `l` sends more (or less) than at its latest shot: emitter trees of exitance
  // ρ Σ (IM − RM) on its surfaces, signed; no luminaires, no natural light (a delta shot).
  EmitterSet delta_emitter_set(int l, DeltaPart part = DeltaPart::whole) const;

  // IM(E,R) and RM(E,R); null when absent.
  const InteractionMesh* mesh(int l, int surface) const { return at(meshes_, l, surface).get(); }
  const InteractionMesh* residual_mesh(int l, int surface) const {
    return at(residual_, l, surface).get();
  }
  void set_mesh(int l, int surface, std::unique_ptr<InteractionMesh> m) {
    at(meshes_, l, surface) = std::move(m);
  }
  // For changes that scale meshes in place (paper §3.1); the caller refreshes the residues.
  InteractionMesh* mesh_for_update(int l, int surface) { return at(meshes_, l, surface).get(); }
  InteractionMesh* residual_mesh_for_update(int l, int surface) {
    return at(residual_, l, surface).get();
  }
  // RM(·,R) ← IM(·,R) for every layer (after R's layer has shot), with their bookings.
  void copy_meshes_into_residual(int surface);
  // The factor RM(l,R) counts with in the energy ledger: IM(l,R)'s when it was copied.
  double residual_booking(int l, int surface) const { return residual_booking_[idx(l, surface)]; }
  void set_residual_booking(int l, int surface, double b) {
    residual_booking_[idx(l, surface)] = b;
  }
  std::vector<const InteractionMesh*> incoming_meshes(int surface) const;

  // res(E,R) in lm (photometric).
  double residue(int l, int surface) const { return residues_[idx(l, surface)]; }
  void set_residue(int l, int surface, double lm) { residues_[idx(l, surface)] = lm; }
  // Unshot flux of a layer: Σ res(·,R) over its surfaces + its own sources if not shot yet.
  double layer_residue(int l) const;
  double total_residue() const;

  Stats& stats() { return stats_; }
  const Stats& stats() const { return stats_; }
  // Receivers' views of the sky through the portals, kept for changes of sky and sun (null:
  // not kept, set_keep_sky_views(false), for a solve nothing will change).
  SkyViewCache* sky_views() const { return sky_views_.get(); }
  void set_keep_sky_views(bool keep);

  // Dynamic changes (solver/dynamic) edit the scene through these, which keep the meshes,
  // residues, layer records and stats in step with it.
  PreparedScene& scene_for_change() { return prepared_; }
  void set_sky(const SkySpec& spec);
  // Takes a layer's surfaces and luminaires out: its meshes, the meshes on its surfaces and
  // their residues are dropped, the BVH is rebuilt without them.
  void remove_layer(int l);
  // Dynamic change "add" (paper §3.3): PreparedScene::add_surfaces, then grows the meshes,
  // residues and layers. Returns the new surface ids.
  std::vector<int> add_surfaces(const std::vector<InputSurface>& surfaces,
                                const std::vector<Layer>& layer_table,
                                const std::vector<Material>& material_table);
  void rebuild_ray_caster();

  // A method other than IM (HR) puts its converged light here; emitter_set(l, true), probes,
  // grids and result blocks then use it.
  void set_surface_solution(std::shared_ptr<const SurfaceSolution> solution) {
    surface_solution_ = std::move(solution);
  }
  const SurfaceSolution* surface_solution() const { return surface_solution_.get(); }

  // Restoring a saved state (io/state), on a state just built from the same scene: RM(E,R)
  // as saved, and the sky as it stood (`with_model` false: the sky was skipped, the scene
  // being closed when it was last set). Layer records are restored by the caller.
  void set_residual_mesh(int l, int surface, std::unique_ptr<InteractionMesh> m) {
    at(residual_, l, surface) = std::move(m);
  }
  void restore_sky(const std::optional<SkySpec>& spec, bool with_model) {
    prepared_.restore_sky(spec, with_model);
  }

 private:
  using MeshGrid = std::vector<std::vector<std::unique_ptr<InteractionMesh>>>;
  static std::unique_ptr<InteractionMesh>& at(MeshGrid& g, int l, int s) {
    return g[static_cast<std::size_t>(l)][static_cast<std::size_t>(s)];
  }
  static const std::unique_ptr<InteractionMesh>& at(const MeshGrid& g, int l, int s) {
    return g[static_cast<std::size_t>(l)][static_cast<std::size_t>(s)];
  }
  EmitterSet emitter_set_from(int l, bool with_reflection, const MeshGrid& reflected) const;
  std::size_t idx(int l, int s) const {
    return static_cast<std::size_t>(l) * prepared_.receivers().size() + static_cast<std::size_t>(s);
  }
  void resize_tables(std::size_t old_layers, std::size_t old_surfaces);

  PreparedScene prepared_;
  GatherSettings gather_;
  std::vector<LayerRecord> layers_;
  MeshGrid meshes_, residual_;
  std::vector<double> residues_;
  std::vector<double> residual_booking_;
  std::unique_ptr<SkyViewCache> sky_views_ = std::make_unique<SkyViewCache>();
  Stats stats_;
  std::shared_ptr<const SurfaceSolution> surface_solution_;
};

}  // namespace imrad
