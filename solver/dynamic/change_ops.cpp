#include "solver/dynamic/change_ops.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "solver/dynamic/shadow_shafts.hpp"
#include "solver/geometry/rotation.hpp"
#include "solver/photometry/intensity_distribution.hpp"
#include "solver/shooting/partial_reshoot.hpp"
#include "solver/shooting/residues.hpp"

namespace imrad {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Scales IM(l,R) for every R per band (the correction of §3.1). Returns the meshes scaled.
int scale_layer_meshes(SolverState& state, int l, const std::vector<double>& factors) {
  int scaled = 0;
  for (const ReceiverSurface& r : state.receivers()) {
    InteractionMesh* m = state.mesh_for_update(l, r.surface_id);
    if (m == nullptr) continue;
    m->scale(factors);
    ++scaled;
  }
  return scaled;
}

int count_meshes(const SolverState& state, int l) {
  int n = 0;
  for (const ReceiverSurface& r : state.receivers()) n += state.mesh(l, r.surface_id) ? 1 : 0;
  return n;
}

int luminaire_layer(const SolverState& state, const std::string& name, std::size_t& index) {
  for (std::size_t l = 0; l < state.layer_count(); ++l) {
    const auto& lums = state.layer(static_cast<int>(l)).luminaires;
    for (std::size_t k = 0; k < lums.size(); ++k)
      if (lums[k].name == name) {
        index = k;
        return static_cast<int>(l);
      }
  }
  throw std::invalid_argument("no luminaire named '" + name + "' in the solved state");
}

// Recomputes IM(l,·) at the final threshold (§3.2): the layer's old meshes are deleted.
int reshoot(SolverState& state, int l) {
  shoot_layer(state, l, state.settings().relative_error);
  return count_meshes(state, l);
}

bool has_portal(const SolverState& state, std::span<const int> surfaces) {
  for (int s : surfaces)
    if (state.receivers()[static_cast<std::size_t>(s)].portal) return true;
  return false;
}

// A geometry change's correction for layer l (§3.3, which re-shoots l whole): with shaft
// re-shoots, IM(l,R) is corrected only where the object (`object`: boxes of its surfaces
// where it was and where it is) can cut R's view of l's emitters, and built on the `added`
// surfaces. Layers of luminaires and surfaces gather only the light the object cuts
// (`changes`, reshoot_difference); natural light, whose sky views are kept per point,
// recomputes the patches in a shaft (reshoot_receivers). Returns the meshes corrected.
int reshoot_around(SolverState& state, int l, std::span<const Box3> object, std::span<const int> added,
                   std::span<const ObjectChange> changes, bool portals_change, const ShootingOptions& options) {
  if (!options.shaft_reshoots) return reshoot(state, l);
  // An opening that comes or goes changes where daylight gets in at all (the culling of
  // receivers that see no opening); a layer with sources not shot yet (a luminous surface
  // added to it) shoots them whole.
  if (portals_change || !state.layer(l).sources_shot) return reshoot(state, l);
  // A layer that reflects re-shoots in part what it sent at its latest shot, at its meshes'
  // scale (kernel_scale()); the light it gains or loses since (the object's share of it
  // among others) is its residue, shot by propagation. Without a known scale, whole.
  if (state.layer(l).kernel_scale() == 0.0) return reshoot(state, l);
  const ShadowShafts shafts(state, l, object);
  std::vector<char> flagged = shafts.receivers();
  std::vector<const InteractionMesh*> before;
  for (const ReceiverSurface& r : state.receivers()) before.push_back(state.mesh(l, r.surface_id));
  std::vector<char> whole(flagged.size(), 0);
  for (int s : added) flagged[static_cast<std::size_t>(s)] = whole[static_cast<std::size_t>(s)] = 1;
  if (options.differential_reshoots && state.layer(l).natural == NaturalLight::Part::none && !changes.empty()) {
    reshoot_difference(state, l, flagged, changes, whole);
  } else {
    // Within a flagged receiver, only the patches in a shaft are recomputed.
    reshoot_receivers(state, l, flagged,
                      [&](std::size_t, const Polygon& patch) { return !shafts.may_change(patch); });
  }
  // The meshes replaced (a receiver the object changed nothing on keeps its mesh).
  int recomputed = 0;
  for (std::size_t i = 0; i < flagged.size(); ++i) {
    const InteractionMesh* now = state.mesh(l, state.receivers()[i].surface_id);
    recomputed += flagged[i] && now != nullptr && now != before[i] ? 1 : 0;
  }
  return recomputed;
}

// The active surfaces' pieces, those of `surfaces` alone (`only`) or all but them.
std::vector<Polygon> blocker_pieces(const SolverState& state, std::span<const int> surfaces, bool only) {
  std::vector<char> listed(state.receivers().size(), 0);
  for (int s : surfaces) listed[static_cast<std::size_t>(s)] = 1;
  std::vector<Polygon> out;
  for (const ReceiverSurface& r : state.receivers())
    if (r.active() && (listed[static_cast<std::size_t>(r.surface_id)] != 0) == only)
      out.insert(out.end(), r.pieces.begin(), r.pieces.end());
  return out;
}

// Brings the kept sky views (sky_view_cache.hpp) up to a change of geometry: drops them all
// when an opening comes or goes (the pieces are the openings'), and those of removed surfaces;
// casts again the rays of views at points whose view of the openings the object (its boxes
// where it was and where it is) can cut, by the sky's shafts.
void refresh_sky_views(SolverState& state, std::span<const Box3> object, bool portals_change) {
  SkyViewCache* views = state.sky_views();
  if (views == nullptr) return;
  int sky = -1;
  for (std::size_t l = 0; l < state.layer_count(); ++l)
    if (state.layer(static_cast<int>(l)).natural == NaturalLight::Part::sky) sky = static_cast<int>(l);
  // Without a sky layer now (a sky of no diffuse light) there are no shafts to test with, and
  // a later set_sky may bring the sky back: nothing is kept.
  if (portals_change || sky < 0) {
    views->clear();
    return;
  }
  const auto& receivers = state.receivers();
  for (const ReceiverSurface& r : receivers)
    if (!r.active()) views->erase(r.surface_id);
  const ShadowShafts shafts(state, sky, object);
  const SkySampling sampling = state.sky_sampling();
  std::vector<std::uint64_t> rays(receivers.size(), 0);
  tbb::parallel_for(std::size_t{0}, receivers.size(), [&](std::size_t i) {
    if (!receivers[i].active()) return;
    SkyCounters counters;
    views->for_each(receivers[i].surface_id, [&](const SkyViewCache::Key& key, std::vector<SkyViewPiece>& pieces) {
      if (shafts.may_change(Box3(key.point, key.point)))
        retrace_sky_view(key.point, state.rays(), sampling, pieces, counters, object);
    });
    rays[i] = counters.sky_rays;
  });
  for (std::uint64_t n : rays) state.stats().rays_cast += n;
}

// Of `surfaces`, those whose back the object (`object`: a caster of its surfaces alone) does
// not close: rays leaving the back of each piece's centre (straight, and tilted 60° six ways)
// that all meet the object mean a box's face; one that gets away, a lone panel, whose back
// the rest of the scene may light.
std::vector<int> surfaces_with_open_backs(const SolverState& state, std::span<const int> surfaces,
                                          const RayCaster& object) {
  std::vector<int> out;
  const double offset_m = 10.0 * state.visibility().ray_epsilon_m;
  const double far_m = 100.0 * state.scene_diameter_m();
  for (int s : surfaces) {
    const ReceiverSurface& r = state.receivers()[static_cast<std::size_t>(s)];
    if (!r.active()) continue;
    const Vec3 back = -r.normal;
    const Vec3 u = back.unitOrthogonal(), v = back.cross(u);
    std::vector<ShadowRay> rays;
    for (const Polygon& piece : r.pieces) {
      const Vec3 origin = polygon_centroid(piece) + offset_m * back;
      rays.push_back(ShadowRay{origin, back, 0.0, far_m});
      for (int k = 0; k < 6; ++k) {
        const double phi = k * std::numbers::pi / 3.0;
        const Vec3 d = 0.5 * back + 0.866 * (std::cos(phi) * u + std::sin(phi) * v);
        rays.push_back(ShadowRay{origin, d.normalized(), 0.0, far_m});
      }
    }
    std::vector<std::uint8_t> blocked(rays.size(), 0);
    object.occluded(rays, blocked);
    if (std::any_of(blocked.begin(), blocked.end(), [](std::uint8_t b) { return b == 0; })) out.push_back(s);
  }
  return out;
}

// The layers other than l whose light l received (a mesh of some light on one of its
// surfaces, not one the culling let through that the walls kept dark), and so shadowed.
std::vector<int> layers_lighting(const SolverState& state, int l) {
  std::vector<int> out;
  const std::vector<double> ones(static_cast<std::size_t>(state.bands()), 1.0);
  for (std::size_t e = 0; e < state.layer_count(); ++e) {
    if (static_cast<int>(e) == l) continue;
    for (int s : state.layer(l).surfaces)
      if (const InteractionMesh* m = state.mesh(static_cast<int>(e), s);
          m != nullptr && weighted_flux_lm(*m, ones, state.photopic_weights()) > 0.0) {
        out.push_back(static_cast<int>(e));
        break;
      }
  }
  return out;
}

}  // namespace

ChangeStats apply_change(SolverState& state, const ChangeSpec& change, const ShootingOptions& options) {
  ChangeStats out;
  out.op = change.op;
  const auto start = Clock::now();
  const Scene& scene = state.scene();
  const int nb = state.bands();
  const int iterations_before = state.stats().iterations;
  const int delta_shots_before = state.stats().delta_shots;
  const double source_before = state.total_source_flux_lm();
  const double ratio_before = source_before > 0.0 ? state.total_residue() / source_before : 0.0;

  if (change.op == "set_reflectance") {
    const int l = scene.find_layer(change.layer);
    if (l < 0) throw std::invalid_argument("no layer '" + change.layer + "'");
    std::vector<double> rho(static_cast<std::size_t>(nb));
    for (int b = 0; b < nb; ++b)
      rho[static_cast<std::size_t>(b)] =
          change.values.size() == 1 ? change.values[0]
                                    : change.values.at(static_cast<std::size_t>(b));
    if (nb == 1 && change.values.size() > 1) {
      // A grey state keeps one band: the photometric mean of the new reflectance.
      double v = 0.0;
      for (std::size_t b = 0; b < change.values.size(); ++b)
        v += scene.spectrum.photopic_weights[b] * change.values[b];
      rho = {v};
    }
    // The light L sends is ρ E: scaling by ρ_new / ρ_old corrects IM(L,·) exactly when every
    // surface of L had the same ρ and L has no luminaires or luminous surfaces.
    LayerRecord& layer = state.layer(l);
    bool scalable = layer.luminaires.empty() && layer.natural == NaturalLight::Part::none;
    std::vector<double> old_rho;
    for (int s : layer.surfaces) {
      ReceiverSurface& r = state.receiver(s);
      if (r.emits()) scalable = false;
      if (old_rho.empty()) old_rho = r.reflectance;
      if (r.reflectance != old_rho) scalable = false;
      r.reflectance = rho;
    }
    layer.reflects = false;
    for (double v : rho) layer.reflects = layer.reflects || v > 0.0;
    std::vector<double> factors(static_cast<std::size_t>(nb), 1.0);
    for (std::size_t b = 0; b < factors.size() && !old_rho.empty(); ++b) {
      if (old_rho[b] <= 0.0) scalable = false;
      else factors[b] = rho[b] / old_rho[b];
    }
    if (scalable) {
      out.meshes_scaled = scale_layer_meshes(state, l, factors);
      layer.sent_flux_lm *= photometric_value(factors, state.photopic_weights());
      layer.scale_received(photometric_value(factors, state.photopic_weights()));
      if (std::all_of(factors.begin(), factors.end(), [&](double f) { return f == factors.front(); })) {
        // res(E,R) = ρ_R ∫|IM − RM| for R in L scales with ρ_R (paper §3.1: the correction
        // scales E's residue); res(L,·) is recomputed, IM(L,·) having scaled but not RM(L,·).
        for (int s : layer.surfaces)
          for (std::size_t e = 0; e < state.layer_count(); ++e)
            state.set_residue(static_cast<int>(e), s, factors.front() * state.residue(static_cast<int>(e), s));
        refresh_residues(state, l, -1);
      } else {
        refresh_residues(state, l, l);  // IM(L,·) scaled; ρ changed on L's receivers
      }
    } else if (layer.shots > 0) {
      out.meshes_recomputed = reshoot(state, l);  // also res(·,R) for R in L, with the new ρ
    } else {
      refresh_residues(state, -1, l);  // ρ changed on L's receivers
    }
  } else if (change.op == "scale_flux" || change.op == "lumens") {
    int l = -1;
    double factor = 1.0;
    if (change.op == "lumens" || !change.luminaire.empty()) {
      std::size_t k = 0;
      l = luminaire_layer(state, change.luminaire, k);
      LuminaireEmitter& e = state.layer(l).luminaires[k];
      const double flux = e.luminaire.distribution.total_flux_lm();
      factor = change.op == "lumens" ? (flux > 0.0 ? change.values.at(0) / flux : 1.0) : change.values.at(0);
      e.luminaire.distribution = e.luminaire.distribution.scaled(factor);
      e.lumens = flux * factor;  // the flux now given: kept by a later set_photometry
      state.layer(l).source_flux_lm += (factor - 1.0) * flux;
      // One luminaire of several: its share of IM(L,·) is unknown, so the layer re-shoots.
      if (state.layer(l).luminaires.size() > 1 || !state.layer(l).surfaces.empty()) {
        out.meshes_recomputed = reshoot(state, l);  // res(L,·) with it
        factor = 1.0;
        l = -1;
      }
    } else {
      l = scene.find_layer(change.layer);
      if (l < 0) throw std::invalid_argument("no layer '" + change.layer + "'");
      factor = change.values.at(0);
      LayerRecord& layer = state.layer(l);
      for (LuminaireEmitter& e : layer.luminaires) {
        e.luminaire.distribution = e.luminaire.distribution.scaled(factor);
        e.lumens = e.luminaire.distribution.total_flux_lm();  // kept by a later set_photometry
      }
      for (int s : layer.surfaces) {
        ReceiverSurface& r = state.receiver(s);
        if (!r.emits()) continue;
        for (double& m : r.exitance_lm_m2) m *= factor;
      }
      layer.source_flux_lm *= factor;
      // A layer that also reflects: its reflected part does not scale; re-shoot it.
      if (layer.reflects || layer.natural != NaturalLight::Part::none) {
        out.meshes_recomputed = reshoot(state, l);  // res(L,·) and res(·,R) for R in L with it
        l = -1;
      }
    }
    if (l >= 0) {
      out.meshes_scaled = scale_layer_meshes(state, l, std::vector<double>(static_cast<std::size_t>(nb), factor));
      state.layer(l).sent_flux_lm *= factor;
      state.layer(l).scale_received(factor);
      refresh_residues(state, l, -1);  // only IM(L,·) changed
    }
  } else if (change.op == "set_spectrum") {
    std::size_t k = 0;
    const int l = luminaire_layer(state, change.luminaire, k);
    LayerRecord& layer = state.layer(l);
    LuminaireEmitter& e = layer.luminaires[k];
    // Spectra are normalised to the luminaire's lumens (Σ w_b s_b = 1): its light scales per
    // band by s_new / s_old, photometrically unchanged.
    std::vector<double> factors(static_cast<std::size_t>(nb), 1.0);
    bool scalable = true;
    if (nb == 1) {
      bool grey = true;
      for (double v : change.values) grey = grey && std::abs(v - change.values.front()) < 1e-12;
      if (!grey)
        throw std::invalid_argument("set_spectrum to a coloured spectrum in a scene solved grey (one band): solve the changed scene from scratch");
    } else {
      if (change.values.size() != static_cast<std::size_t>(nb))
        throw std::invalid_argument("set_spectrum: " + std::to_string(nb) + " band values expected");
      for (std::size_t b = 0; b < factors.size(); ++b) {
        if (e.band_factors.at(b) > 0.0) factors[b] = change.values[b] / e.band_factors[b];
        else scalable = scalable && change.values[b] == 0.0;  // a band it had no light in
      }
      e.band_factors = change.values;
    }
    // The correction scales IM(L,·) (paper §3.1) when the luminaire is all L sends; with other
    // luminaires or surfaces in L its share is unknown and L re-shoots.
    scalable = scalable && layer.luminaires.size() == 1 && layer.surfaces.empty();
    if (scalable) {
      out.meshes_scaled = scale_layer_meshes(state, l, factors);
      refresh_residues(state, l, -1);  // only IM(L,·) changed
    } else if (layer.shots > 0) {
      out.meshes_recomputed = reshoot(state, l);
    }
  } else if (change.op == "set_photometry" || change.op == "aim") {
    std::size_t k = 0;
    const int l = luminaire_layer(state, change.luminaire, k);
    LuminaireEmitter& e = state.layer(l).luminaires[k];
    if (change.op == "set_photometry") {
      const double flux = e.luminaire.distribution.total_flux_lm();
      IntensityDistribution d(*change.photometry);
      const double new_flux = d.total_flux_lm();
      // A luminaire whose flux was given (`lumens` in the scene, or a lumens / scale_flux
      // change since) keeps it; otherwise the file's own values.
      const bool keep = e.lumens.has_value();
      if (keep && new_flux > 0.0) d = d.scaled(*e.lumens / new_flux);
      e.luminaire.distribution = d;
      e.luminaire.max_lit_gamma_deg = max_lit_gamma_deg(d);
      state.layer(l).source_flux_lm += d.total_flux_lm() - flux;
    } else {
      e.luminaire.frame = LuminaireFrame(Vec3(change.values.at(0), change.values.at(1), change.values.at(2)), e.spin_deg);
    }
    out.meshes_recomputed = reshoot(state, l);  // res(L,·) with it: nothing else changed
  } else if (change.op == "set_sun" || change.op == "set_sky") {
    if (!state.sky_spec()) throw std::invalid_argument(change.op + " needs a sky in the scene");
    SkySpec spec = change.op == "set_sky" ? *change.sky : *state.sky_spec();
    if (change.op == "set_sun") spec.sun = change.sun;
    // Both natural layers are deleted and recomputed (the sun lights the ground the sky sees).
    std::vector<int> natural;
    for (std::size_t l = 0; l < state.layer_count(); ++l)
      if (state.layer(static_cast<int>(l)).natural != NaturalLight::Part::none) natural.push_back(static_cast<int>(l));
    state.set_sky(spec);
    for (std::size_t l = 0; l < state.layer_count(); ++l)
      if (state.layer(static_cast<int>(l)).natural != NaturalLight::Part::none &&
          std::find(natural.begin(), natural.end(), static_cast<int>(l)) == natural.end())
        natural.push_back(static_cast<int>(l));
    for (int l : natural) {
      for (const ReceiverSurface& r : state.receivers()) state.set_mesh(l, r.surface_id, nullptr);
      // A shot updates res(l,·); a layer the new sky no longer has keeps no meshes.
      if (state.layer(l).natural != NaturalLight::Part::none) out.meshes_recomputed += reshoot(state, l);
      else refresh_residues(state, l, -1);
    }
  } else if (change.op == "remove") {
    const int l = scene.find_layer(change.layer);
    if (l < 0) throw std::invalid_argument("no layer '" + change.layer + "'");
    // The layers that shot at L (have a mesh on one of its surfaces) re-shoot: the shadows
    // L cast disappear (§3.3).
    std::vector<int> lit_it = layers_lighting(state, l);
    const std::vector<Box3> object = merge_boxes(surface_boxes(state, state.layer(l).surfaces));
    const bool portals_change = has_portal(state, state.layer(l).surfaces);
    const std::unique_ptr<RayCaster> removed =
        make_embree_ray_caster(blocker_pieces(state, state.layer(l).surfaces, true));
    // A one-sided surface receives on its front only: a layer that lit only its back has no
    // mesh on it, yet shadowed what lay beyond. Where the object does not close its surfaces'
    // backs, the layers whose light reaches a back re-shoot too.
    const std::vector<int> open_backs = surfaces_with_open_backs(state, state.layer(l).surfaces, *removed);
    if (!open_backs.empty())
      for (std::size_t e = 0; e < state.layer_count(); ++e) {
        const int ei = static_cast<int>(e);
        if (ei == l || state.layer(ei).shots == 0 || std::find(lit_it.begin(), lit_it.end(), ei) != lit_it.end())
          continue;
        if (layer_reaches(state, ei, open_backs, true)) lit_it.push_back(ei);
      }
    state.remove_layer(l);
    refresh_sky_views(state, object, portals_change);
    // The light the layer's surfaces cut and nothing else does comes back (the scene now is
    // the scene without them).
    const ObjectChange gone{removed.get(), &state.rays(), object, 1.0, state.occluders()};
    for (int e : lit_it)
      if (state.layer(e).shots > 0)
        out.meshes_recomputed += reshoot_around(state, e, object, {}, {&gone, 1}, portals_change, options);
    refresh_all_residues(state);
  } else if (change.op == "add" || change.op == "move") {
    std::vector<int> skip;     // layers whose light is gone with their old surfaces (move)
    std::vector<int> lit_old;  // layers that lit the moved surfaces where they were
    std::vector<int> added;
    std::vector<Box3> object;  // where the surfaces were (move) and where they are
    std::unique_ptr<RayCaster> moved_from;  // the moved surfaces where they were
    bool portals_change = false;
    if (change.op == "add") {
      if (change.added_surfaces.empty()) throw std::invalid_argument("add: no surfaces to add");
      added = state.add_surfaces(change.added_surfaces, change.added_layer_table, change.added_material_table);
    } else {
      const int l = scene.find_layer(change.layer);
      if (l < 0) throw std::invalid_argument("no layer '" + change.layer + "'");
      if (!state.layer(l).luminaires.empty())
        throw std::invalid_argument("move of layer '" + change.layer +
                                    "' with luminaires: move its surfaces in a layer of their own, aim luminaires with \"aim\"");
      // move = remove + add (§3.3) of the layer's surfaces, rotated (X, Y, Z about the origin)
      // and translated as a geometry transform.
      const Eigen::Matrix3d rotation = rotation_xyz_deg(Vec3(change.values.at(3), change.values.at(4), change.values.at(5)));
      const Vec3 translation(change.values.at(0), change.values.at(1), change.values.at(2));
      std::vector<InputSurface> moved;
      for (int s : state.layer(l).surfaces) {
        InputSurface copy = scene.surfaces.at(static_cast<std::size_t>(s));
        for (Vec3& v : copy.vertices) v = rotation * v + translation;
        for (Polygon& piece : copy.convex_pieces)
          for (Vec3& v : piece) v = rotation * v + translation;
        copy.normal = (rotation * copy.normal).normalized();
        moved.push_back(std::move(copy));
      }
      const std::vector<Layer> layer_table = scene.layers;
      const std::vector<Material> material_table = scene.materials;
      lit_old = layers_lighting(state, l);
      object = merge_boxes(surface_boxes(state, state.layer(l).surfaces));
      portals_change = has_portal(state, state.layer(l).surfaces);
      moved_from = make_embree_ray_caster(blocker_pieces(state, state.layer(l).surfaces, true));
      state.remove_layer(l);
      added = state.add_surfaces(moved, layer_table, material_table);
      skip.push_back(l);
    }
    const std::vector<Box3> object_from = object;  // move: where the surfaces were
    const std::vector<Box3> object_to = merge_boxes(surface_boxes(state, added));
    object.insert(object.end(), object_to.begin(), object_to.end());
    portals_change = portals_change || has_portal(state, added);
    refresh_sky_views(state, object, portals_change);
    // The light the surfaces cut where they were comes back, what they cut where they are
    // goes, each of what nothing else cuts (the rest: the scene without them at either place).
    const std::unique_ptr<RayCaster> moved_to = make_embree_ray_caster(blocker_pieces(state, added, true));
    const std::vector<Polygon> rest_pieces = blocker_pieces(state, added, false);
    const std::unique_ptr<RayCaster> rest = make_embree_ray_caster(rest_pieces);
    const OccluderCulling rest_occluders(rest_pieces, state.visibility().ray_epsilon_m);
    std::vector<ObjectChange> changes;
    if (moved_from) changes.push_back(ObjectChange{moved_from.get(), rest.get(), object_from, 1.0, &rest_occluders});
    changes.push_back(ObjectChange{moved_to.get(), rest.get(), object_to, -1.0, &rest_occluders});
    // Paper §3.3: of the layers that have shot, those whose light reaches the new surfaces
    // (either side: they shadow what is behind) re-shoot, which lights them and casts their
    // shadows, as do the layers that lit the moved surfaces where they were. The others would
    // send the new surfaces nothing and are left alone. Layers that never shot wait for
    // propagation.
    for (std::size_t e = 0; e < state.layer_count(); ++e) {
      const int ei = static_cast<int>(e);
      if (state.layer(ei).shots == 0 || std::find(skip.begin(), skip.end(), ei) != skip.end()) continue;
      if (layer_reaches(state, ei, added) || std::find(lit_old.begin(), lit_old.end(), ei) != lit_old.end())
        out.meshes_recomputed += reshoot_around(state, ei, object, added, changes, portals_change, options);
    }
    refresh_all_residues(state);
  } else {
    throw std::invalid_argument("change op '" + change.op + "' is not implemented in this version");
  }
  out.correction_s = seconds_since(start);

  if (!options.propagate_changes) {
    out.iterations = state.stats().iterations - iterations_before;
    return out;
  }
  // Propagation: the shooting loop continues from the corrected state.
  const auto propagate_start = Clock::now();
  ShootingOptions propagate = options;
  propagate.on_step = nullptr;
  propagate.delta_shots = options.delta_propagation;
  // As converged as before the change (a scratch solve ends below its criterion, after its
  // final sweep): stopping at the criterion would leave up to 1% of the flux unshot, of
  // either sign, on top of what the scratch solve leaves.
  propagate.target_ratio = ratio_before;
  solve(state, propagate);
  out.propagation_s = seconds_since(propagate_start);
  out.iterations = state.stats().iterations - iterations_before;
  out.delta_shots = state.stats().delta_shots - delta_shots_before;
  return out;
}

}  // namespace imrad
