#include "solver/shooting/direct_emitters.hpp"

#include <tbb/parallel_for.h>

namespace imrad {

EmitterSet source_emitters(const PreparedScene& scene, int l, SkyViewCache* sky_views) {
  const LayerSources& layer = scene.layer(l);
  EmitterSet set;
  for (const LuminaireEmitter& e : layer.luminaires) set.luminaires.push_back(&e);
  if (layer.natural != NaturalPart::none && scene.sky()) {
    set.natural.part = layer.natural;
    set.natural.sky = scene.sky();
    set.natural.portals = &scene.portals();
    set.natural.sky_views = sky_views;
    set.natural.sky_sampling = scene.sky_sampling();
    set.natural.sun_sampling = scene.sun_sampling();
  }
  return set;
}

EmitterSet direct_emitter_set(const PreparedScene& scene, int l, SkyViewCache* sky_views) {
  EmitterSet set = source_emitters(scene, l, sky_views);
  const LayerSources& layer = scene.layer(l);
  std::vector<std::shared_ptr<const EmitterSurfaceTree>> trees(layer.surfaces.size());
  tbb::parallel_for(std::size_t{0}, layer.surfaces.size(), [&](std::size_t k) {
    const ReceiverSurface& r = scene.receivers()[static_cast<std::size_t>(layer.surfaces[k])];
    if (r.removed || !r.emits()) return;
    auto tree = std::make_shared<EmitterSurfaceTree>(
        build_emitter_tree(r.surface_id, r.normal, r.pieces, {}, r.reflectance, r.exitance_lm_m2,
                           scene.photopic_weights()));
    if (tree->flux_lm > 0.0) trees[k] = std::move(tree);
  });
  for (auto& t : trees)
    if (t) set.surfaces.push_back(std::move(t));
  return set;
}

}  // namespace imrad
