#include "solver/dynamic/change_corrections.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "solver/dynamic/change_support.hpp"
#include "solver/dynamic/shadow_shafts.hpp"
#include "solver/geometry/rotation.hpp"
#include "solver/shooting/residues.hpp"

namespace imrad {

using namespace change_support;

void correct(ImState& state, const RemoveLayer& op, const ShootingOptions& options,
             ChangeStats& out) {
  const Scene& scene = state.prepared().scene();
  const int l = scene.find_layer(op.layer);
  if (l < 0) throw std::invalid_argument("no layer '" + op.layer + "'");
  // The layers that shot at L (have a mesh on one of its surfaces) re-shoot: the shadows
  // L cast disappear (§3.3).
  std::vector<int> lit_it = layers_lighting(state, l);
  const std::vector<Box3> object = merge_boxes(surface_boxes(state, state.sources(l).surfaces));
  const bool portals_change = has_portal(state, state.sources(l).surfaces);
  const std::unique_ptr<RayCaster> removed =
      make_embree_ray_caster(blocker_pieces(state, state.sources(l).surfaces, true));
  // A one-sided surface receives on its front only: a layer that lit only its back has no
  // mesh on it, yet shadowed what lay beyond. Where the object does not close its surfaces'
  // backs, the layers whose light reaches a back re-shoot too.
  const std::vector<int> open_backs =
      surfaces_with_open_backs(state, state.sources(l).surfaces, *removed);
  if (!open_backs.empty())
    for (std::size_t e = 0; e < state.layer_count(); ++e) {
      const int ei = static_cast<int>(e);
      if (ei == l || state.layer(ei).shots == 0 ||
          std::find(lit_it.begin(), lit_it.end(), ei) != lit_it.end())
        continue;
      if (layer_reaches(state, ei, open_backs, true)) lit_it.push_back(ei);
    }
  state.remove_layer(l);
  refresh_sky_views(state, object, portals_change);
  // The light the layer's surfaces cut and nothing else does comes back (the scene now is
  // the scene without them).
  const ObjectChange gone{removed.get(), &state.prepared().rays(), object, 1.0,
                          state.prepared().occluders()};
  for (int e : lit_it)
    if (state.layer(e).shots > 0)
      out.meshes_recomputed +=
          reshoot_around(state, e, object, {}, {&gone, 1}, portals_change, options);
  refresh_all_residues(state);
}

namespace {

// add, or move (= remove + add of the layer's surfaces, transformed); exactly one is given.
void add_or_move(ImState& state, const AddSurfaces* add, const MoveLayer* move,
                 const ShootingOptions& options, ChangeStats& out) {
  const Scene& scene = state.prepared().scene();
  std::vector<int> skip;     // layers whose light is gone with their old surfaces (move)
  std::vector<int> lit_old;  // layers that lit the moved surfaces where they were
  std::vector<int> added;
  std::vector<Box3> object;               // where the surfaces were (move) and where they are
  std::unique_ptr<RayCaster> moved_from;  // the moved surfaces where they were
  bool portals_change = false;
  if (add != nullptr) {
    if (add->surfaces.empty()) throw std::invalid_argument("add: no surfaces to add");
    added = state.add_surfaces(add->surfaces, add->layer_table, add->material_table);
  } else {
    const int l = scene.find_layer(move->layer);
    if (l < 0) throw std::invalid_argument("no layer '" + move->layer + "'");
    if (!state.sources(l).luminaires.empty())
      throw std::invalid_argument("move of layer '" + move->layer +
                                  "' with luminaires: move its surfaces in a layer of their own, "
                                  "aim luminaires with \"aim\"");
    // move = remove + add (§3.3) of the layer's surfaces, rotated (X, Y, Z about the origin)
    // and translated as a geometry transform.
    const Eigen::Matrix3d rotation = rotation_xyz_deg(move->rotate_deg);
    const Vec3 translation = move->translate_m;
    std::vector<InputSurface> moved;
    for (int s : state.sources(l).surfaces) {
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
    object = merge_boxes(surface_boxes(state, state.sources(l).surfaces));
    portals_change = has_portal(state, state.sources(l).surfaces);
    moved_from = make_embree_ray_caster(blocker_pieces(state, state.sources(l).surfaces, true));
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
  const std::unique_ptr<RayCaster> moved_to =
      make_embree_ray_caster(blocker_pieces(state, added, true));
  const std::vector<Polygon> rest_pieces = blocker_pieces(state, added, false);
  const std::unique_ptr<RayCaster> rest = make_embree_ray_caster(rest_pieces);
  const OccluderCulling rest_occluders(rest_pieces, state.prepared().visibility().ray_epsilon_m);
  std::vector<ObjectChange> changes;
  if (moved_from)
    changes.push_back(
        ObjectChange{moved_from.get(), rest.get(), object_from, 1.0, &rest_occluders});
  changes.push_back(ObjectChange{moved_to.get(), rest.get(), object_to, -1.0, &rest_occluders});
  // Paper §3.3: of the layers that have shot, those whose light reaches the new surfaces
  // (either side: they shadow what is behind) re-shoot, which lights them and casts their
  // shadows, as do the layers that lit the moved surfaces where they were. The others would
  // send the new surfaces nothing and are left alone. Layers that never shot wait for
  // propagation.
  for (std::size_t e = 0; e < state.layer_count(); ++e) {
    const int ei = static_cast<int>(e);
    if (state.layer(ei).shots == 0 || std::find(skip.begin(), skip.end(), ei) != skip.end())
      continue;
    if (layer_reaches(state, ei, added) ||
        std::find(lit_old.begin(), lit_old.end(), ei) != lit_old.end())
      out.meshes_recomputed +=
          reshoot_around(state, ei, object, added, changes, portals_change, options);
  }
  refresh_all_residues(state);
}

}  // namespace

void correct(ImState& state, const AddSurfaces& op, const ShootingOptions& options,
             ChangeStats& out) {
  add_or_move(state, &op, nullptr, options, out);
}

void correct(ImState& state, const MoveLayer& op, const ShootingOptions& options,
             ChangeStats& out) {
  add_or_move(state, nullptr, &op, options, out);
}

}  // namespace imrad
