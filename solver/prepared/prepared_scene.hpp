#pragma once
// A scene made ready for any method (IM, HR, the path-traced reference): receivers as convex
// pieces, the computed bands, the ray caster and the occluder culling, each layer's
// luminaires and surfaces, the sky and the portals. It holds no light: the IM state
// (solver/shooting/im_state.hpp) and HR's solution are built on it.
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "solver/geometry/coplanar_overlap.hpp"
#include "solver/geometry/occluder_culling.hpp"
#include "solver/kernels/portal_opening.hpp"
#include "solver/kernels/sky_kernel.hpp"
#include "solver/kernels/visible_form_factor.hpp"
#include "solver/mesh/mesh_builder.hpp"
#include "solver/prepared/layer_sources.hpp"
#include "solver/raycast/ray_caster.hpp"
#include "solver/scene/scene.hpp"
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
  // Pieces of the faces drawn over this one in its plane (geometry/coplanar_overlap): there it
  // is hidden, and neither receives nor reflects light.
  std::vector<Polygon> covered_by;
  bool reflects() const;
  bool emits() const { return !exitance_lm_m2.empty() && exitance_lm_m2.front() > 0.0; }
  bool active() const { return !portal && !removed; }  // receives, reflects, blocks
};

class PreparedScene {
 public:
  // Builds receivers, bands (one when the scene is grey), the BVH and the layers' sources.
  // `settings` is the scene's solver block after command-line overrides.
  PreparedScene(const Scene& scene, const SolverSettings& settings);

  const Scene& scene() const { return scene_; }
  const SolverSettings& settings() const { return settings_; }
  int bands() const { return static_cast<int>(weights_.size()); }
  const std::vector<double>& photopic_weights() const { return weights_; }
  const RayCaster& rays() const { return *rays_; }
  // Whole-pair culling by the largest blockers (built with the ray caster, same polygons).
  const OccluderCulling* occluders() const { return occluders_.get(); }
  const VisibilitySettings& visibility() const { return visibility_; }
  double scene_diameter_m() const { return scene_diameter_m_; }
  RefinementSettings refinement(double relative_error) const;

  const std::vector<ReceiverSurface>& receivers() const { return receivers_; }
  std::size_t layer_count() const { return layers_.size(); }
  const LayerSources& layer(int l) const { return layers_[static_cast<std::size_t>(l)]; }
  bool layer_has_sources(int l) const { return layer(l).source_flux_lm > 0.0; }
  double total_source_flux_lm() const;

  const SkyModel* sky() const { return sky_ ? &*sky_ : nullptr; }
  const std::vector<PortalOpening>& portals() const { return portals_; }
  // How the sky and the sun are sampled in this scene (ray offsets and reach).
  SkySampling sky_sampling() const;
  SunSampling sun_sampling() const;
  // The sky as it stands after the changes so far (the scene's, initially).
  const std::optional<SkySpec>& sky_spec() const { return sky_spec_; }

  // Dynamic changes (solver/dynamic, through the IM state) edit the scene through these.
  ReceiverSurface& receiver(int surface) { return receivers_[static_cast<std::size_t>(surface)]; }
  LayerSources& layer(int l) { return layers_[static_cast<std::size_t>(l)]; }
  // A new sky (and sun): natural layers get their part and an estimate of their flux, or
  // none when the scene is closed (no ray from any surface leaves it).
  void set_sky(const SkySpec& spec);
  // Restoring a saved state: the sky as it stood (`with_model` false: the sky was skipped, the
  // scene being closed when it was last set).
  void restore_sky(const std::optional<SkySpec>& spec, bool with_model);
  // Marks a layer's surfaces removed and drops its luminaires; the BVH is rebuilt without them.
  void remove_layer(int l);
  // Appends surfaces (layer and material indices into the given tables; layers and materials
  // are matched by name, new ones appended) and rebuilds the BVH. Returns the new surface ids.
  // Throws std::invalid_argument for a coloured material in a scene prepared grey (one band).
  std::vector<int> add_surfaces(const std::vector<InputSurface>& surfaces,
                                const std::vector<Layer>& layer_table,
                                const std::vector<Material>& material_table);
  // Surfaces added by dynamic changes since the scene was prepared.
  int added_surface_count() const { return added_surfaces_; }
  // Layers and materials those additions appended to the scene (at the end of its tables).
  int added_layer_count() const { return added_layers_; }
  int added_material_count() const { return added_materials_; }
  // Faces drawn over each other in one plane, found whenever the geometry is (re)built.
  const std::vector<CoveredFace>& covered_faces() const { return covered_faces_; }
  // Planes this close count as one (what the rays' offset cannot tell apart).
  double coplanar_tolerance_m() const { return 2.0 * visibility_.ray_epsilon_m; }
  // Portal surfaces drawn facing the sky and turned to face their room (portal_orientation).
  int turned_portal_count() const { return turned_portals_; }
  // The BVH, the occluder culling and the covered faces, from the active surfaces.
  void rebuild_ray_caster();
  void turn_portals_into_rooms();

  // Writes what preparation found into `stats`: bands computed and collapsed, input surfaces,
  // convex pieces, layers, the acceleration structure's size, a closed scene's skipped sky.
  void report(Stats& stats) const;

 private:
  Scene scene_;  // a copy: dynamic changes add surfaces, layers and materials to it
  SolverSettings settings_;
  std::vector<double> weights_;
  std::unique_ptr<RayCaster> rays_;
  std::unique_ptr<OccluderCulling> occluders_;
  VisibilitySettings visibility_;
  double scene_diameter_m_ = 1.0;
  std::vector<ReceiverSurface> receivers_;
  std::vector<LayerSources> layers_;
  std::optional<SkyModel> sky_;
  std::optional<SkySpec> sky_spec_;
  std::vector<PortalOpening> portals_;
  bool grey_ = false;
  bool sky_closed_scene_ = false;
  int convex_pieces_ = 0;
  int added_surfaces_ = 0, added_layers_ = 0, added_materials_ = 0;
  int turned_portals_ = 0;
  std::vector<CoveredFace> covered_faces_;
  void update_covered_faces();
};

// Photometric value Σ w_b x_b of per-band values.
double photometric_value(std::span<const double> bands, const std::vector<double>& weights);

}  // namespace imrad
