#include "solver/shooting/solver_state.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "solver/photometry/intensity_distribution.hpp"

namespace imrad {
namespace {

bool all_equal(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [&](double x) { return std::abs(x - v.front()) <= 1e-12 * std::abs(v.front()); });
}

// A scene is grey when no material and no source distinguishes the bands: then one band is
// computed whatever the scene declares (stats.skipped.bands_collapsed).
bool scene_is_grey(const Scene& scene) {
  for (const Material& m : scene.materials)
    if (!all_equal(m.reflectance)) return false;
  for (const Luminaire& l : scene.luminaires)
    if (!l.spectrum.empty() && !all_equal(l.spectrum)) return false;
  return true;
}

// Bounding box of the surfaces (and luminaires, when `with_luminaires`).
Eigen::AlignedBox3d scene_bounds(const Scene& scene, bool with_luminaires) {
  Eigen::AlignedBox3d box;
  for (const InputSurface& s : scene.surfaces)
    for (const Vec3& v : s.vertices) box.extend(v);
  if (with_luminaires)
    for (const Luminaire& l : scene.luminaires) box.extend(l.position);
  return box;
}

double footprint_area_m2(const Scene& scene) {
  const Eigen::AlignedBox3d box = scene_bounds(scene, false);
  return box.isEmpty() ? 1.0 : std::max(1e-6, box.sizes().x() * box.sizes().y());
}

double scene_diameter(const Scene& scene) {
  const Eigen::AlignedBox3d box = scene_bounds(scene, true);
  return box.isEmpty() ? 1.0 : std::max(1e-6, box.diagonal().norm());
}

// True when none of 256 cosine-distributed rays from the centre of every surface piece
// escapes (a conservative test: one escaping ray keeps daylight).
bool scene_is_closed(const std::vector<ReceiverSurface>& receivers, const RayCaster& rays,
                     double epsilon_m, double far_m) {
  constexpr int kSide = 16;
  std::vector<ShadowRay> batch;
  std::vector<std::uint8_t> blocked;
  for (const ReceiverSurface& r : receivers) {
    if (r.portal) continue;
    const Vec3& n = r.normal;
    const Vec3 t = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
    const Vec3 b = n.cross(t);
    for (const Polygon& piece : r.pieces) {
      const Vec3 origin = polygon_centroid(piece) + 4.0 * epsilon_m * n;
      batch.clear();
      for (int i = 0; i < kSide; ++i)
        for (int j = 0; j < kSide; ++j) {
          const double u = (i + 0.5) / kSide, phi = 2.0 * M_PI * (j + 0.5) / kSide;
          const double radius = std::sqrt(u);
          batch.push_back(ShadowRay{origin,
                                    radius * std::cos(phi) * t + radius * std::sin(phi) * b +
                                        std::sqrt(1.0 - u) * n,
                                    epsilon_m, far_m});
        }
      blocked.assign(batch.size(), 0);
      rays.occluded(batch, blocked);
      for (std::uint8_t x : blocked)
        if (!x) return false;
    }
  }
  return true;
}

std::vector<double> pick_bands(const std::vector<double>& values, bool grey) {
  if (grey) return {values.empty() ? 0.0 : values.front()};
  return values;
}

}  // namespace

double photometric_value(std::span<const double> bands, const std::vector<double>& weights) {
  double v = 0.0;
  for (std::size_t b = 0; b < weights.size(); ++b) v += weights[b] * bands[b];
  return v;
}

bool ReceiverSurface::reflects() const {
  for (double r : reflectance)
    if (r > 0.0) return true;
  return false;
}

SolverState::SolverState(const Scene& scene, const SolverSettings& settings)
    : scene_(scene), settings_(settings) {
  const bool grey = scene_is_grey(scene);
  weights_ = grey ? std::vector<double>{1.0} : scene.spectrum.photopic_weights;
  stats_.bands_computed = bands();
  stats_.skipped.bands_collapsed =
      grey ? static_cast<std::uint64_t>(std::max(0, scene.band_count() - 1)) : 0;

  // Ray offsets scale with the scene: 2e-6 of its size (20 µm in a 10 m room).
  scene_diameter_m_ = scene_diameter(scene);
  visibility_.ray_epsilon_m = 2e-6 * scene_diameter_m_;

  layers_.resize(scene.layers.size());
  std::vector<Polygon> blockers;
  receivers_.reserve(scene.surfaces.size());
  for (const InputSurface& s : scene.surfaces) {
    const Material& m = scene.materials[static_cast<std::size_t>(s.material)];
    ReceiverSurface r;
    r.surface_id = s.id;
    r.layer = s.layer;
    r.normal = s.normal;
    r.pieces = s.convex_pieces;
    r.area_m2 = s.area_m2;
    r.portal = m.portal;
    r.reflectance = pick_bands(m.reflectance, grey);
    r.exitance_lm_m2.assign(static_cast<std::size_t>(bands()), m.portal ? 0.0 : m.exitance_lm_m2);
    if (m.portal) {
      // A portal's front faces into the room (SPEC: it marks where sky and sun enter).
      for (const Polygon& p : s.convex_pieces)
        portals_.push_back(PortalOpening{p, s.normal, m.transmittance});
    } else {
      for (const Polygon& p : s.convex_pieces) blockers.push_back(p);
      LayerRecord& layer = layers_[static_cast<std::size_t>(s.layer)];
      layer.surfaces.push_back(s.id);
      layer.reflects = layer.reflects || r.reflects();
      if (r.emits()) layer.source_flux_lm += m.exitance_lm_m2 * s.area_m2;
    }
    receivers_.push_back(std::move(r));
  }
  rays_ = make_embree_ray_caster(blockers);
  occluders_ = std::make_unique<OccluderCulling>(blockers, visibility_.ray_epsilon_m);
  stats_.memory_bytes.acceleration_structure = rays_->memory_bytes();

  for (const Luminaire& l : scene.luminaires) {
    LuminaireEmitter e{PointLuminaire{l.position, LuminaireFrame(l.aim, l.spin_deg),
                                      IntensityDistribution(l.photometry), 180.0},
                       {}, l.name, l.lumens, l.spin_deg};
    if (l.lumens) {
      const double flux = e.luminaire.distribution.total_flux_lm();
      if (flux > 0.0) e.luminaire.distribution = e.luminaire.distribution.scaled(*l.lumens / flux);
    }
    e.luminaire.max_lit_gamma_deg = max_lit_gamma_deg(e.luminaire.distribution);
    e.band_factors = grey ? std::vector<double>{1.0} : l.spectrum;
    if (e.band_factors.size() != static_cast<std::size_t>(bands()))
      e.band_factors.assign(static_cast<std::size_t>(bands()), 1.0);
    LayerRecord& layer = layers_[static_cast<std::size_t>(l.layer)];
    layer.source_flux_lm += e.luminaire.distribution.total_flux_lm();
    layer.luminaires.push_back(std::move(e));
  }

  if (scene.sky) set_sky(*scene.sky);

  meshes_.resize(scene.layers.size());
  residual_.resize(scene.layers.size());
  for (auto& per_layer : meshes_) per_layer.resize(scene.surfaces.size());
  for (auto& per_layer : residual_) per_layer.resize(scene.surfaces.size());
  residues_.assign(scene.layers.size() * scene.surfaces.size(), 0.0);
  stats_.input_surfaces = static_cast<int>(scene.surfaces.size());
  stats_.layers = static_cast<int>(scene.layers.size());
  for (const InputSurface& s : scene.surfaces) stats_.convex_pieces += static_cast<int>(s.convex_pieces.size());
}

SkySampling SolverState::sky_sampling() const {
  SkySampling s;
  s.ray_epsilon_m = visibility_.ray_epsilon_m;
  s.ray_far_m = 100.0 * scene_diameter_m_;
  return s;
}

SunSampling SolverState::sun_sampling() const {
  SunSampling s;
  s.ray_epsilon_m = visibility_.ray_epsilon_m;
  s.ray_far_m = 100.0 * scene_diameter_m_;
  return s;
}

void SolverState::set_keep_sky_views(bool keep) {
  if (!keep) sky_views_.reset();
  else if (!sky_views_) sky_views_ = std::make_unique<SkyViewCache>();
}

void SolverState::set_sky(const SkySpec& spec) {
  sky_spec_ = spec;
  for (LayerRecord& layer : layers_)
    if (layer.natural != NaturalLight::Part::none) {
      layer.natural = NaturalLight::Part::none;
      layer.source_flux_lm = 0.0;
      layer.sources_shot = false;
    }
  sky_.reset();
  if (portals_.empty() && scene_is_closed(receivers_, *rays_, visibility_.ray_epsilon_m,
                                          100.0 * scene_diameter_m_)) {
    // Detected once: no ray from any surface leaves the scene, so no daylight can enter.
    stats_.skipped.sky_closed_scene = 1;
    return;
  }
  const Scene& scene = scene_;
  SkySpec named = spec;
  if (scene.sky) {
    named.sky_layer = scene.sky->sky_layer;
    named.sun_layer = scene.sky->sun_layer;
  }
  sky_.emplace(make_sky_model(named));
  {
    // What enters is known only once the layer has shot; until then an estimate of the flux
    // through the openings (or over the scene's footprint) ranks it among the sources.
    double opening_m2 = 0.0;
    for (const PortalOpening& p : portals_) opening_m2 += polygon_area(p.polygon);
    if (opening_m2 <= 0.0) opening_m2 = footprint_area_m2(scene);
    const int sky_layer = scene.find_layer(named.sky_layer);
    const int sun_layer = scene.find_layer(named.sun_layer);
    if (sky_layer >= 0 && sky_->diffuse_horizontal_lux() > 0.0) {
      layers_[static_cast<std::size_t>(sky_layer)].natural = NaturalLight::Part::sky;
      layers_[static_cast<std::size_t>(sky_layer)].source_flux_lm =
          sky_->diffuse_horizontal_lux() * opening_m2;
    }
    if (sun_layer >= 0 && sky_->has_sun()) {
      layers_[static_cast<std::size_t>(sun_layer)].natural = NaturalLight::Part::sun;
      layers_[static_cast<std::size_t>(sun_layer)].source_flux_lm =
          sky_->sun_direct_normal_lux() * std::max(0.0, sky_->sun_direction().z()) * opening_m2;
    }
  }
}

void SolverState::restore_sky(const std::optional<SkySpec>& spec, bool with_model) {
  sky_spec_ = spec;
  sky_.reset();
  if (!spec || !with_model) return;
  SkySpec named = *spec;  // the layer names are the scene's, as in set_sky
  if (scene_.sky) {
    named.sky_layer = scene_.sky->sky_layer;
    named.sun_layer = scene_.sky->sun_layer;
  }
  sky_.emplace(make_sky_model(named));
}

void SolverState::rebuild_ray_caster() {
  std::vector<Polygon> blockers;
  for (const ReceiverSurface& r : receivers_)
    if (r.active())
      for (const Polygon& p : r.pieces) blockers.push_back(p);
  rays_ = make_embree_ray_caster(blockers);
  occluders_ = std::make_unique<OccluderCulling>(blockers, visibility_.ray_epsilon_m);
  stats_.memory_bytes.acceleration_structure = rays_->memory_bytes();
}

std::vector<int> SolverState::add_surfaces(const std::vector<InputSurface>& surfaces,
                                           const std::vector<Layer>& layer_table,
                                           const std::vector<Material>& material_table) {
  const std::size_t old_count = receivers_.size();
  const std::size_t old_layers = layers_.size();
  std::vector<int> ids;
  for (const InputSurface& given : surfaces) {
    const Layer& layer_def = layer_table.at(static_cast<std::size_t>(given.layer));
    const Material& m = material_table.at(static_cast<std::size_t>(given.material));
    if (bands() == 1)
      for (double v : m.reflectance)
        if (std::abs(v - m.reflectance.front()) > 1e-12)
          throw std::invalid_argument("adding a coloured material ('" + m.name +
                                      "') to a scene solved grey (one band): solve the changed scene from scratch");
    int l = scene_.find_layer(layer_def.name);
    if (l < 0) {
      scene_.layers.push_back(layer_def);
      layers_.emplace_back();
      ++added_layers_;
      l = static_cast<int>(scene_.layers.size() - 1);
    }
    int material = -1;
    for (std::size_t i = 0; i < scene_.materials.size(); ++i)
      if (scene_.materials[i].name == m.name) material = static_cast<int>(i);
    if (material < 0) {
      scene_.materials.push_back(m);
      ++added_materials_;
      material = static_cast<int>(scene_.materials.size() - 1);
    }
    InputSurface s = given;
    s.id = static_cast<int>(receivers_.size());
    s.layer = l;
    s.material = material;
    ReceiverSurface r;
    r.surface_id = s.id;
    r.layer = l;
    r.normal = s.normal;
    r.pieces = s.convex_pieces;
    r.area_m2 = s.area_m2;
    r.portal = m.portal;
    r.reflectance = pick_bands(m.reflectance, bands() == 1);
    r.exitance_lm_m2.assign(static_cast<std::size_t>(bands()), m.portal ? 0.0 : m.exitance_lm_m2);
    if (m.portal) {
      for (const Polygon& p : s.convex_pieces) portals_.push_back(PortalOpening{p, s.normal, m.transmittance});
    } else {
      LayerRecord& record = layers_[static_cast<std::size_t>(l)];
      record.surfaces.push_back(s.id);
      record.reflects = record.reflects || r.reflects();
      if (r.emits()) {
        record.source_flux_lm += m.exitance_lm_m2 * s.area_m2;
        record.sources_shot = false;  // the new emitter's own light is still to be shot
      }
    }
    stats_.convex_pieces += static_cast<int>(s.convex_pieces.size());
    scene_.surfaces.push_back(std::move(s));
    receivers_.push_back(std::move(r));
    ids.push_back(static_cast<int>(receivers_.size() - 1));
  }
  // Grow the (layer × surface) tables: new rows for new layers, new columns for new surfaces.
  std::vector<double> residues(layers_.size() * receivers_.size(), 0.0);
  for (std::size_t l = 0; l < old_layers; ++l)
    for (std::size_t s = 0; s < old_count; ++s) residues[l * receivers_.size() + s] = residues_[l * old_count + s];
  residues_ = std::move(residues);
  meshes_.resize(layers_.size());
  residual_.resize(layers_.size());
  for (auto& per_layer : meshes_) per_layer.resize(receivers_.size());
  for (auto& per_layer : residual_) per_layer.resize(receivers_.size());
  added_surfaces_ += static_cast<int>(ids.size());
  stats_.input_surfaces = static_cast<int>(receivers_.size());
  stats_.layers = static_cast<int>(layers_.size());
  rebuild_ray_caster();
  return ids;
}

void SolverState::remove_layer(int l) {
  LayerRecord& layer = this->layer(l);
  for (int s : layer.surfaces) {
    receivers_[static_cast<std::size_t>(s)].removed = true;
    for (std::size_t e = 0; e < layers_.size(); ++e) {
      at(meshes_, static_cast<int>(e), s).reset();
      at(residual_, static_cast<int>(e), s).reset();
      set_residue(static_cast<int>(e), s, 0.0);
    }
  }
  for (std::size_t s = 0; s < receivers_.size(); ++s) {
    at(meshes_, l, static_cast<int>(s)).reset();
    // RM(l,R) stays: what R shot of l's light is now unbalanced, and R's layer re-shoots.
  }
  layer.surfaces.clear();
  layer.luminaires.clear();
  layer.source_flux_lm = 0.0;
  layer.sent_flux_lm = 0.0;
  layer.raw_received_lm = 0.0;
  layer.received_lm = 0.0;
  layer.abs_raw_received_lm = 0.0;
  layer.reflects = false;
  rebuild_ray_caster();
}

RefinementSettings SolverState::refinement(double relative_error) const {
  RefinementSettings r;
  r.relative_error = relative_error;
  r.max_samples_per_patch = settings_.max_samples_per_patch;
  r.min_sample_distance_m = settings_.min_sample_distance;
  r.photopic_weights = weights_;
  r.vertex_inset_m = 5.0 * visibility_.ray_epsilon_m;
  return r;
}

double SolverState::total_source_flux_lm() const {
  double flux = 0.0;
  for (const LayerRecord& l : layers_) flux += l.source_flux_lm;
  return flux;
}

std::vector<const InteractionMesh*> SolverState::incoming_meshes(int surface) const {
  std::vector<const InteractionMesh*> out;
  for (std::size_t l = 0; l < layers_.size(); ++l) out.push_back(mesh(static_cast<int>(l), surface));
  return out;
}

EmitterSet SolverState::emitter_set(int l, bool with_reflection) const {
  return emitter_set_from(l, with_reflection, meshes_);
}

EmitterSet SolverState::last_shot_emitter_set(int l) const { return emitter_set_from(l, true, residual_); }

EmitterSet SolverState::emitter_set_from(int l, bool with_reflection, const MeshGrid& reflected) const {
  const LayerRecord& layer = this->layer(l);
  EmitterSet set;
  for (const LuminaireEmitter& e : layer.luminaires) set.luminaires.push_back(&e);
  if (layer.natural != NaturalLight::Part::none && sky_) {
    set.natural.part = layer.natural;
    set.natural.sky = &*sky_;
    set.natural.portals = &portals_;
    set.natural.sky_views = sky_views_.get();
    set.natural.sky_sampling = sky_sampling();
    set.natural.sun_sampling = sun_sampling();
  }
  std::vector<std::shared_ptr<const EmitterSurfaceTree>> trees(layer.surfaces.size());
  tbb::parallel_for(std::size_t{0}, layer.surfaces.size(), [&](std::size_t k) {
    const ReceiverSurface& r = receivers_[static_cast<std::size_t>(layer.surfaces[k])];
    if (r.removed) return;
    if (with_reflection && surface_solution_ && &reflected == &meshes_) {
      trees[k] = surface_solution_->emitter_tree(r.surface_id);
      return;
    }
    const bool reflecting = with_reflection && r.reflects();
    if (!reflecting && !r.emits()) return;
    std::vector<const InteractionMesh*> incoming;
    if (reflecting)
      for (std::size_t e = 0; e < layers_.size(); ++e) incoming.push_back(at(reflected, static_cast<int>(e), r.surface_id).get());
    auto tree = std::make_shared<EmitterSurfaceTree>(build_emitter_tree(
        r.surface_id, r.normal, r.pieces, incoming, r.reflectance, r.exitance_lm_m2, weights_));
    if (tree->flux_lm > 0.0) trees[k] = std::move(tree);
  });
  for (auto& t : trees)
    if (t) set.surfaces.push_back(std::move(t));
  return set;
}

EmitterSet SolverState::delta_emitter_set(int l, DeltaPart part) const {
  const LayerRecord& layer = this->layer(l);
  EmitterSet set;
  std::vector<std::shared_ptr<const EmitterSurfaceTree>> trees(layer.surfaces.size());
  tbb::parallel_for(std::size_t{0}, layer.surfaces.size(), [&](std::size_t k) {
    const ReceiverSurface& r = receivers_[static_cast<std::size_t>(layer.surfaces[k])];
    if (r.removed || !r.reflects()) return;
    // Only the layers whose light on R changed (res(E,R) > 0): the others cancel.
    std::vector<const InteractionMesh*> incoming, residual;
    for (std::size_t e = 0; e < layers_.size(); ++e) {
      if (!(residue(static_cast<int>(e), r.surface_id) > 0.0)) continue;
      incoming.push_back(mesh(static_cast<int>(e), r.surface_id));
      residual.push_back(residual_mesh(static_cast<int>(e), r.surface_id));
    }
    if (incoming.empty()) return;
    auto tree = std::make_shared<EmitterSurfaceTree>(build_emitter_delta_tree(
        r.surface_id, r.normal, r.pieces, incoming, residual, r.reflectance, weights_, part));
    if (tree->abs_flux_lm > 0.0) trees[k] = std::move(tree);
  });
  for (auto& t : trees)
    if (t) set.surfaces.push_back(std::move(t));
  return set;
}

void SolverState::copy_meshes_into_residual(int surface) {
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const InteractionMesh* m = mesh(static_cast<int>(l), surface);
    at(residual_, static_cast<int>(l), surface) = m ? std::make_unique<InteractionMesh>(*m) : nullptr;
  }
}

double SolverState::layer_residue(int l) const {
  const LayerRecord& layer = this->layer(l);
  double res = layer.sources_shot ? 0.0 : layer.source_flux_lm;
  for (int s : layer.surfaces)
    for (std::size_t e = 0; e < layers_.size(); ++e) res += residue(static_cast<int>(e), s);
  return res;
}

double SolverState::total_residue() const {
  double res = 0.0;
  for (std::size_t l = 0; l < layers_.size(); ++l) res += layer_residue(static_cast<int>(l));
  return res;
}

}  // namespace imrad
