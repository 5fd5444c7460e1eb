#pragma once
// The light a layer sends that needs no mesh: its luminaires, natural light and its luminous
// surfaces at their own exitance M. Shared by the IM state (direct light) and HR's source
// links, which take a prepared scene only.
#include "solver/kernels/sky_view_cache.hpp"
#include "solver/prepared/prepared_scene.hpp"
#include "solver/shooting/emitter_sources.hpp"

namespace imrad {

// Layer `l`'s luminaires and natural light; `sky_views` (may be null) keeps receivers' views.
EmitterSet source_emitters(const PreparedScene& scene, int l, SkyViewCache* sky_views);
// source_emitters and the emitter trees of the layer's luminous surfaces (exitance M).
EmitterSet direct_emitter_set(const PreparedScene& scene, int l, SkyViewCache* sky_views);

}  // namespace imrad
