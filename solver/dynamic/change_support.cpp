#include "solver/dynamic/change_support.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "solver/dynamic/shadow_shafts.hpp"
#include "solver/shooting/residues.hpp"

namespace imrad::change_support {

// Scales IM(l,R) for every R per band (the correction of §3.1). Returns the meshes scaled.
int scale_layer_meshes(ImState& state, int l, const std::vector<double>& factors) {
  int scaled = 0;
  for (const ReceiverSurface& r : state.prepared().receivers()) {
    InteractionMesh* m = state.mesh_for_update(l, r.surface_id);
    if (m == nullptr) continue;
    m->scale(factors);
    ++scaled;
  }
  return scaled;
}

int count_meshes(const ImState& state, int l) {
  int n = 0;
  for (const ReceiverSurface& r : state.prepared().receivers())
    n += state.mesh(l, r.surface_id) ? 1 : 0;
  return n;
}

int luminaire_layer(const ImState& state, const std::string& name, std::size_t& index) {
  for (std::size_t l = 0; l < state.layer_count(); ++l) {
    const auto& lums = state.sources(static_cast<int>(l)).luminaires;
    for (std::size_t k = 0; k < lums.size(); ++k)
      if (lums[k].name == name) {
        index = k;
        return static_cast<int>(l);
      }
  }
  throw std::invalid_argument("no luminaire named '" + name + "' in the solved state");
}

// Recomputes IM(l,·) at the final threshold (§3.2): the layer's old meshes are deleted.
int reshoot(ImState& state, int l) {
  shoot_layer(state, l, state.prepared().settings().relative_error);
  return count_meshes(state, l);
}

bool has_portal(const ImState& state, std::span<const int> surfaces) {
  for (int s : surfaces)
    if (state.prepared().receivers()[static_cast<std::size_t>(s)].portal) return true;
  return false;
}

// A geometry change's correction for layer l (§3.3, which re-shoots l whole): with shaft
// re-shoots, IM(l,R) is corrected only where the object (`object`: boxes of its surfaces
// where it was and where it is) can cut R's view of l's emitters, and built on the `added`
// surfaces. Layers of luminaires and surfaces gather only the light the object cuts
// (`changes`, reshoot_difference); natural light, whose sky views are kept per point,
// recomputes the patches in a shaft (reshoot_receivers). Returns the meshes corrected.
int reshoot_around(ImState& state, int l, std::span<const Box3> object, std::span<const int> added,
                   std::span<const ObjectChange> changes, bool portals_change,
                   const ShootingOptions& options) {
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
  for (const ReceiverSurface& r : state.prepared().receivers())
    before.push_back(state.mesh(l, r.surface_id));
  std::vector<char> whole(flagged.size(), 0);
  for (int s : added) flagged[static_cast<std::size_t>(s)] = whole[static_cast<std::size_t>(s)] = 1;
  if (options.differential_reshoots && state.sources(l).natural == NaturalPart::none &&
      !changes.empty()) {
    reshoot_difference(state, l, flagged, changes, whole);
  } else {
    // Within a flagged receiver, only the patches in a shaft are recomputed.
    reshoot_receivers(state, l, flagged,
                      [&](std::size_t, const Polygon& patch) { return !shafts.may_change(patch); });
  }
  // The meshes replaced (a receiver the object changed nothing on keeps its mesh).
  int recomputed = 0;
  for (std::size_t i = 0; i < flagged.size(); ++i) {
    const InteractionMesh* now = state.mesh(l, state.prepared().receivers()[i].surface_id);
    recomputed += flagged[i] && now != nullptr && now != before[i] ? 1 : 0;
  }
  return recomputed;
}

// The active surfaces' pieces, those of `surfaces` alone (`only`) or all but them.
std::vector<Polygon> blocker_pieces(const ImState& state, std::span<const int> surfaces,
                                    bool only) {
  std::vector<char> listed(state.prepared().receivers().size(), 0);
  for (int s : surfaces) listed[static_cast<std::size_t>(s)] = 1;
  std::vector<Polygon> out;
  for (const ReceiverSurface& r : state.prepared().receivers())
    if (r.active() && (listed[static_cast<std::size_t>(r.surface_id)] != 0) == only)
      out.insert(out.end(), r.pieces.begin(), r.pieces.end());
  return out;
}

// Brings the kept sky views (sky_view_cache.hpp) up to a change of geometry: drops them all
// when an opening comes or goes (the pieces are the openings'), and those of removed surfaces;
// casts again the rays of views at points whose view of the openings the object (its boxes
// where it was and where it is) can cut, by the sky's shafts.
void refresh_sky_views(ImState& state, std::span<const Box3> object, bool portals_change) {
  SkyViewCache* views = state.sky_views();
  if (views == nullptr) return;
  int sky = -1;
  for (std::size_t l = 0; l < state.layer_count(); ++l)
    if (state.sources(static_cast<int>(l)).natural == NaturalPart::sky) sky = static_cast<int>(l);
  // Without a sky layer now (a sky of no diffuse light) there are no shafts to test with, and
  // a later set_sky may bring the sky back: nothing is kept.
  if (portals_change || sky < 0) {
    views->clear();
    return;
  }
  const auto& receivers = state.prepared().receivers();
  for (const ReceiverSurface& r : receivers)
    if (!r.active()) views->erase(r.surface_id);
  const ShadowShafts shafts(state, sky, object);
  const SkySampling sampling = state.prepared().sky_sampling();
  std::vector<std::uint64_t> rays(receivers.size(), 0);
  tbb::parallel_for(std::size_t{0}, receivers.size(), [&](std::size_t i) {
    if (!receivers[i].active()) return;
    SkyCounters counters;
    views->for_each(receivers[i].surface_id, [&](const SkyViewCache::Key& key,
                                                 std::vector<SkyViewPiece>& pieces) {
      if (shafts.may_change(Box3(key.point, key.point)))
        retrace_sky_view(key.point, state.prepared().rays(), sampling, pieces, counters, object);
    });
    rays[i] = counters.sky_rays;
  });
  for (std::uint64_t n : rays) state.stats().rays_cast += n;
}

// Of `surfaces`, those whose back the object (`object`: a caster of its surfaces alone) does
// not close: rays leaving the back of each piece's centre (straight, and tilted 60° six ways)
// that all meet the object mean a box's face; one that gets away, a lone panel, whose back
// the rest of the scene may light.
std::vector<int> surfaces_with_open_backs(const ImState& state, std::span<const int> surfaces,
                                          const RayCaster& object) {
  std::vector<int> out;
  const double offset_m = 10.0 * state.prepared().visibility().ray_epsilon_m;
  const double far_m = 100.0 * state.prepared().scene_diameter_m();
  for (int s : surfaces) {
    const ReceiverSurface& r = state.prepared().receivers()[static_cast<std::size_t>(s)];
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
    if (std::any_of(blocked.begin(), blocked.end(), [](std::uint8_t b) { return b == 0; }))
      out.push_back(s);
  }
  return out;
}

// The layers other than l whose light l received (a mesh of some light on one of its
// surfaces, not one the culling let through that the walls kept dark), and so shadowed.
std::vector<int> layers_lighting(const ImState& state, int l) {
  std::vector<int> out;
  const std::vector<double> ones(static_cast<std::size_t>(state.prepared().bands()), 1.0);
  for (std::size_t e = 0; e < state.layer_count(); ++e) {
    if (static_cast<int>(e) == l) continue;
    for (int s : state.sources(l).surfaces)
      if (const InteractionMesh* m = state.mesh(static_cast<int>(e), s);
          m != nullptr && weighted_flux_lm(*m, ones, state.prepared().photopic_weights()) > 0.0) {
        out.push_back(static_cast<int>(e));
        break;
      }
  }
  return out;
}

}  // namespace imrad::change_support
