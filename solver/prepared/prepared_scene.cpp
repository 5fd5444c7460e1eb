#include "solver/prepared/prepared_scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/photometry/intensity_distribution.hpp"
#include "solver/prepared/portal_orientation.hpp"

namespace imrad {
namespace {

bool all_equal(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [&](double x) {
    return std::abs(x - v.front()) <= 1e-12 * std::abs(v.front());
  });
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
          batch.push_back(ShadowRay{
              origin,
              radius * std::cos(phi) * t + radius * std::sin(phi) * b + std::sqrt(1.0 - u) * n,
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

PreparedScene::PreparedScene(const Scene& scene, const SolverSettings& settings)
    : scene_(scene), settings_(settings) {
  grey_ = scene_is_grey(scene);
  weights_ = grey_ ? std::vector<double>{1.0} : scene.spectrum.photopic_weights;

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
    r.reflectance = pick_bands(m.reflectance, grey_);
    r.exitance_lm_m2.assign(static_cast<std::size_t>(bands()), m.portal ? 0.0 : m.exitance_lm_m2);
    if (m.portal) {
      // A portal's front faces into the room (SPEC: it marks where sky and sun enter); one
      // drawn the other way is turned once the blockers are known.
      for (const Polygon& p : s.convex_pieces)
        portals_.push_back(PortalOpening{p, s.normal, m.transmittance, s.id});
    } else {
      for (const Polygon& p : s.convex_pieces) blockers.push_back(p);
      LayerSources& layer = layers_[static_cast<std::size_t>(s.layer)];
      layer.surfaces.push_back(s.id);
      layer.reflects = layer.reflects || r.reflects();
      if (r.emits()) layer.source_flux_lm += m.exitance_lm_m2 * s.area_m2;
    }
    receivers_.push_back(std::move(r));
  }
  rays_ = make_embree_ray_caster(blockers);
  occluders_ = std::make_unique<OccluderCulling>(blockers, visibility_.ray_epsilon_m);
  update_covered_faces();
  turn_portals_into_rooms();

  for (const Luminaire& l : scene.luminaires) {
    LuminaireEmitter e{PointLuminaire{l.position, LuminaireFrame(l.aim, l.spin_deg),
                                      IntensityDistribution(l.photometry), 180.0},
                       {},
                       l.name,
                       l.lumens,
                       l.spin_deg};
    if (l.lumens) {
      const double flux = e.luminaire.distribution.total_flux_lm();
      if (flux > 0.0) e.luminaire.distribution = e.luminaire.distribution.scaled(*l.lumens / flux);
    }
    e.luminaire.max_lit_gamma_deg = max_lit_gamma_deg(e.luminaire.distribution);
    e.band_factors = grey_ ? std::vector<double>{1.0} : l.spectrum;
    if (e.band_factors.size() != static_cast<std::size_t>(bands()))
      e.band_factors.assign(static_cast<std::size_t>(bands()), 1.0);
    LayerSources& layer = layers_[static_cast<std::size_t>(l.layer)];
    layer.source_flux_lm += e.luminaire.distribution.total_flux_lm();
    layer.luminaires.push_back(std::move(e));
  }

  if (scene.sky) set_sky(*scene.sky);
  for (const InputSurface& s : scene.surfaces)
    convex_pieces_ += static_cast<int>(s.convex_pieces.size());
}

void PreparedScene::report(Stats& stats) const {
  stats.bands_computed = bands();
  stats.skipped.bands_collapsed =
      grey_ ? static_cast<std::uint64_t>(std::max(0, scene_.band_count() - 1)) : 0;
  stats.memory_bytes.acceleration_structure = rays_->memory_bytes();
  stats.input_surfaces = static_cast<int>(receivers_.size());
  stats.layers = static_cast<int>(layers_.size());
  stats.convex_pieces = convex_pieces_;
  if (sky_closed_scene_) stats.skipped.sky_closed_scene = 1;
}

SkySampling PreparedScene::sky_sampling() const {
  SkySampling s;
  s.ray_epsilon_m = visibility_.ray_epsilon_m;
  s.ray_far_m = 100.0 * scene_diameter_m_;
  return s;
}

SunSampling PreparedScene::sun_sampling() const {
  SunSampling s;
  s.ray_epsilon_m = visibility_.ray_epsilon_m;
  s.ray_far_m = 100.0 * scene_diameter_m_;
  return s;
}

void PreparedScene::set_sky(const SkySpec& spec) {
  sky_spec_ = spec;
  for (LayerSources& layer : layers_)
    if (layer.natural != NaturalPart::none) {
      layer.natural = NaturalPart::none;
      layer.source_flux_lm = 0.0;
    }
  sky_.reset();
  if (portals_.empty() &&
      scene_is_closed(receivers_, *rays_, visibility_.ray_epsilon_m, 100.0 * scene_diameter_m_)) {
    // Detected once: no ray from any surface leaves the scene, so no daylight can enter.
    sky_closed_scene_ = true;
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
      layers_[static_cast<std::size_t>(sky_layer)].natural = NaturalPart::sky;
      layers_[static_cast<std::size_t>(sky_layer)].source_flux_lm =
          sky_->diffuse_horizontal_lux() * opening_m2;
    }
    if (sun_layer >= 0 && sky_->has_sun()) {
      layers_[static_cast<std::size_t>(sun_layer)].natural = NaturalPart::sun;
      layers_[static_cast<std::size_t>(sun_layer)].source_flux_lm =
          sky_->sun_direct_normal_lux() * std::max(0.0, sky_->sun_direction().z()) * opening_m2;
    }
  }
}

void PreparedScene::restore_sky(const std::optional<SkySpec>& spec, bool with_model) {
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

void PreparedScene::rebuild_ray_caster() {
  std::vector<Polygon> blockers;
  for (const ReceiverSurface& r : receivers_)
    if (r.active())
      for (const Polygon& p : r.pieces) blockers.push_back(p);
  rays_ = make_embree_ray_caster(blockers);
  occluders_ = std::make_unique<OccluderCulling>(blockers, visibility_.ray_epsilon_m);
  update_covered_faces();
}

void PreparedScene::update_covered_faces() {
  std::vector<PlanarFace> faces;
  for (ReceiverSurface& r : receivers_) {
    r.covered_by.clear();
    if (r.active()) faces.push_back({r.surface_id, r.normal, r.pieces, r.area_m2});
  }
  covered_faces_ = find_covered_faces(faces, coplanar_tolerance_m());
  for (const CoveredFace& c : covered_faces_) {
    const ReceiverSurface& covering = receivers_[static_cast<std::size_t>(c.covering)];
    std::vector<Polygon>& hidden = receivers_[static_cast<std::size_t>(c.covered)].covered_by;
    hidden.insert(hidden.end(), covering.pieces.begin(), covering.pieces.end());
  }
}

std::vector<int> PreparedScene::add_surfaces(const std::vector<InputSurface>& surfaces,
                                             const std::vector<Layer>& layer_table,
                                             const std::vector<Material>& material_table) {
  std::vector<int> ids;
  for (const InputSurface& given : surfaces) {
    const Layer& layer_def = layer_table.at(static_cast<std::size_t>(given.layer));
    const Material& m = material_table.at(static_cast<std::size_t>(given.material));
    if (bands() == 1)
      for (double v : m.reflectance)
        if (std::abs(v - m.reflectance.front()) > 1e-12)
          throw std::invalid_argument(
              "adding a coloured material ('" + m.name +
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
      for (const Polygon& p : s.convex_pieces)
        portals_.push_back(PortalOpening{p, s.normal, m.transmittance, s.id});
    } else {
      LayerSources& record = layers_[static_cast<std::size_t>(l)];
      record.surfaces.push_back(s.id);
      record.reflects = record.reflects || r.reflects();
      if (r.emits()) record.source_flux_lm += m.exitance_lm_m2 * s.area_m2;
    }
    convex_pieces_ += static_cast<int>(s.convex_pieces.size());
    scene_.surfaces.push_back(std::move(s));
    receivers_.push_back(std::move(r));
    ids.push_back(static_cast<int>(receivers_.size() - 1));
  }
  added_surfaces_ += static_cast<int>(ids.size());
  rebuild_ray_caster();
  turn_portals_into_rooms();
  return ids;
}

void PreparedScene::turn_portals_into_rooms() {
  if (portals_.empty()) return;
  for (const int id : face_portals_into_rooms(portals_, *rays_, visibility_.ray_epsilon_m,
                                              100.0 * scene_diameter_m_)) {
    ReceiverSurface& r = receivers_[static_cast<std::size_t>(id)];
    r.normal = -r.normal;
    for (Polygon& piece : r.pieces) std::reverse(piece.begin(), piece.end());
    ++turned_portals_;
  }
}

void PreparedScene::remove_layer(int l) {
  LayerSources& layer = this->layer(l);
  for (int s : layer.surfaces) receivers_[static_cast<std::size_t>(s)].removed = true;
  layer.surfaces.clear();
  layer.luminaires.clear();
  layer.source_flux_lm = 0.0;
  layer.reflects = false;
  rebuild_ray_caster();
}

RefinementSettings PreparedScene::refinement(double relative_error) const {
  RefinementSettings r;
  r.relative_error = relative_error;
  r.max_samples_per_patch = settings_.max_samples_per_patch;
  r.min_sample_distance_m = settings_.min_sample_distance;
  r.photopic_weights = weights_;
  r.vertex_inset_m = 5.0 * visibility_.ray_epsilon_m;
  return r;
}

double PreparedScene::total_source_flux_lm() const {
  double flux = 0.0;
  for (const LayerSources& l : layers_) flux += l.source_flux_lm;
  return flux;
}

}  // namespace imrad
