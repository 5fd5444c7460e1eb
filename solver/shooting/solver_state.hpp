#pragma once
// Everything the solver keeps between steps: receivers as convex pieces, the computed bands,
// the ray caster, each layer's luminaires, IM(E,R) and RM(E,R) for every layer E and surface
// R, and the residues res(E,R) (paper §2.3).
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "solver/mesh/mesh_builder.hpp"
#include "solver/progress.hpp"
#include "solver/raycast/ray_caster.hpp"
#include "solver/scene/scene.hpp"
#include "solver/shooting/emitter_sources.hpp"
#include "solver/shooting/surface_solution.hpp"
#include "solver/stats.hpp"

namespace imrad {

struct ReceiverSurface {
  int surface_id = 0;
  int layer = 0;
  Vec3 normal = Vec3::UnitZ();
  std::vector<Polygon> pieces;
  double area_m2 = 0.0;
  bool portal = false;
  bool removed = false;                // taken out of the scene by a dynamic change
  std::vector<double> reflectance;     // per computed band
  std::vector<double> exitance_lm_m2;  // emitted, per computed band (grey: the same in each)
  bool reflects() const;
  bool emits() const { return !exitance_lm_m2.empty() && exitance_lm_m2.front() > 0.0; }
  bool active() const { return !portal && !removed; }  // receives, reflects, blocks
};

// What the shooting loop knows of a layer.
struct LayerRecord {
  std::vector<int> surfaces;             // its input surfaces (not portals)
  std::vector<LuminaireEmitter> luminaires;
  double source_flux_lm = 0.0;           // luminaires + luminous surfaces (photometric)
  bool sources_shot = false;             // its own emission has been shot once
  int shots = 0;
  double last_threshold = 0.0;           // refinement threshold of its latest shot
  double sent_flux_lm = 0.0;             // flux it sent in its latest shot
  bool reflects = false;                 // has a surface with ρ > 0
  // What IM(l,·) received before and after EnergyConservation rescaled it (photometric lm,
  // signed), over its latest whole shot and the delta shots since, and Σ |before|: the ratio
  // is the scale of the meshes, applied to the patches a partial re-shoot recomputes.
  double raw_received_lm = 0.0;
  double received_lm = 0.0;
  double abs_raw_received_lm = 0.0;
  NaturalLight::Part natural = NaturalLight::Part::none;  // the sky's or the sun's layer

  // received / raw; 1 before any shot; 0 when unknown: deltas of both signs that nearly
  // cancel (a ratio of differences), or a scale beyond what one shot's rescale allows.
  double kernel_scale(double max_rescale = 0.05) const {
    if (abs_raw_received_lm == 0.0) return 1.0;
    if (raw_received_lm < 0.5 * abs_raw_received_lm) return 0.0;
    const double scale = received_lm / raw_received_lm;
    return std::abs(scale - 1.0) <= 2.0 * max_rescale ? scale : 0.0;
  }
  // A change that scales IM(l,·) by `factor` (photometric) scales what it received.
  void scale_received(double factor) {
    raw_received_lm *= factor;
    received_lm *= factor;
    abs_raw_received_lm *= std::abs(factor);
  }
};

class SolverState {
 public:
  // Builds receivers, bands (one when the scene is grey), the BVH and the layers' sources.
  // `settings` is the scene's solver block after command-line overrides.
  SolverState(const Scene& scene, const SolverSettings& settings);

  const Scene& scene() const { return scene_; }
  const SolverSettings& settings() const { return settings_; }
  int bands() const { return static_cast<int>(weights_.size()); }
  const std::vector<double>& photopic_weights() const { return weights_; }
  const RayCaster& rays() const { return *rays_; }
  // Whole-pair culling by the largest blockers (built with the ray caster, same polygons).
  const OccluderCulling* occluders() const { return occluders_.get(); }
  const VisibilitySettings& visibility() const { return visibility_; }
  const GatherSettings& gather() const { return gather_; }
  double scene_diameter_m() const { return scene_diameter_m_; }
  RefinementSettings refinement(double relative_error) const;

  const std::vector<ReceiverSurface>& receivers() const { return receivers_; }
  std::size_t layer_count() const { return layers_.size(); }
  const LayerRecord& layer(int l) const { return layers_[static_cast<std::size_t>(l)]; }
  LayerRecord& layer(int l) { return layers_[static_cast<std::size_t>(l)]; }
  bool layer_has_sources(int l) const { return layer(l).source_flux_lm > 0.0; }
  double total_source_flux_lm() const;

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
  // RM(·,R) ← IM(·,R) for every layer (after R's layer has shot).
  void copy_meshes_into_residual(int surface);
  std::vector<const InteractionMesh*> incoming_meshes(int surface) const;

  // res(E,R) in lm (photometric).
  double residue(int l, int surface) const { return residues_[idx(l, surface)]; }
  void set_residue(int l, int surface, double lm) { residues_[idx(l, surface)] = lm; }
  // Unshot flux of a layer: Σ res(·,R) over its surfaces + its own sources if not shot yet.
  double layer_residue(int l) const;
  double total_residue() const;

  Stats& stats() { return stats_; }
  const Stats& stats() const { return stats_; }
  const SkyModel* sky() const { return sky_ ? &*sky_ : nullptr; }
  const std::vector<PortalOpening>& portals() const { return portals_; }
  // Receivers' views of the sky through the portals, kept for changes of sky and sun (null:
  // not kept, set_keep_sky_views(false), for a solve nothing will change).
  SkyViewCache* sky_views() const { return sky_views_.get(); }
  // How the sky and the sun are sampled in this scene (ray offsets and reach).
  SkySampling sky_sampling() const;
  SunSampling sun_sampling() const;
  void set_keep_sky_views(bool keep);
  // The sky as it stands after the changes so far (the scene's, initially).
  const std::optional<SkySpec>& sky_spec() const { return sky_spec_; }

  // Dynamic changes (solver/dynamic) edit the state through these.
  ReceiverSurface& receiver(int surface) { return receivers_[static_cast<std::size_t>(surface)]; }
  void set_sky(const SkySpec& spec);
  // Takes a layer's surfaces and luminaires out: its meshes, the meshes on its surfaces and
  // their residues are dropped, the BVH is rebuilt without them.
  void remove_layer(int l);
  // Dynamic change "add" (paper §3.3): appends the surfaces (layer and material indices into
  // the given tables; layers and materials are matched by name, new ones appended), grows the
  // meshes, residues and layers, and rebuilds the BVH. Returns the new surface ids. Throws
  // std::invalid_argument for a coloured material in a state solved grey (one band).
  std::vector<int> add_surfaces(const std::vector<InputSurface>& surfaces,
                                const std::vector<Layer>& layer_table,
                                const std::vector<Material>& material_table);
  // Surfaces added by dynamic changes since the state was built from its scene.
  int added_surface_count() const { return added_surfaces_; }
  // Layers and materials those additions appended to the scene (at the end of its tables).
  int added_layer_count() const { return added_layers_; }
  int added_material_count() const { return added_materials_; }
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
  void restore_sky(const std::optional<SkySpec>& spec, bool with_model);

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
    return static_cast<std::size_t>(l) * receivers_.size() + static_cast<std::size_t>(s);
  }

  Scene scene_;  // a copy: dynamic changes add surfaces, layers and materials to it
  SolverSettings settings_;
  std::vector<double> weights_;
  std::unique_ptr<RayCaster> rays_;
  std::unique_ptr<OccluderCulling> occluders_;
  VisibilitySettings visibility_;
  GatherSettings gather_;
  double scene_diameter_m_ = 1.0;
  std::vector<ReceiverSurface> receivers_;
  std::vector<LayerRecord> layers_;
  MeshGrid meshes_, residual_;
  std::vector<double> residues_;
  std::optional<SkyModel> sky_;
  std::optional<SkySpec> sky_spec_;
  std::vector<PortalOpening> portals_;
  std::unique_ptr<SkyViewCache> sky_views_ = std::make_unique<SkyViewCache>();
  Stats stats_;
  std::shared_ptr<const SurfaceSolution> surface_solution_;
  int added_surfaces_ = 0, added_layers_ = 0, added_materials_ = 0;
};

// Photometric value Σ w_b x_b of per-band values.
double photometric_value(std::span<const double> bands, const std::vector<double>& weights);

}  // namespace imrad
