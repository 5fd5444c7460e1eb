#pragma once
// Re-shoots of one layer after a change of geometry (paper §3.3 re-shoots the layer whole):
// only the receivers, and patches, whose view of the layer's emitters the object can cut.
#include <functional>
#include <span>
#include <vector>

#include "solver/geometry/occluder_culling.hpp"
#include "solver/geometry/shaft.hpp"
#include "solver/raycast/ray_caster.hpp"
#include "solver/shooting/shooting.hpp"

namespace imrad {

// Dynamic changes of geometry (paper §3.3, narrowed to the receivers a shaft test flags):
// IM(l,R) is recomputed where `flagged[R]` (indexed like receivers()), at the final threshold,
// from what l sent at its latest shot (its luminaires, natural light, and ρ Σ RM(·,S) + M on
// its surfaces) at the scale EnergyConservation gave its meshes (LayerRecord::kernel_scale(),
// which must be known: throws std::logic_error), so the meshes left alone and the recomputed
// ones are of one shot; res(l,R) is updated there. RM is untouched: l has not shot again, and
// what l's surfaces gained or lost since is their residue. With `unchanged` (receiver index,
// patch polygon: whether the change cannot alter the light there), the old IM(l,R) keeps
// those patches (rebuild_interaction_mesh). Reflected light is then balanced as a whole shot
// is (`conservation`), every IM(l,·) rescaled by one factor. Returns the wall time.
double reshoot_receivers(
    ImState& state, int l, const std::vector<char>& flagged,
    const std::function<bool(std::size_t receiver, const Polygon&)>& unchanged = {},
    const EnergyConservation& conservation = {});

// An object whose shadows a change takes away (sign +1: removed, or moved from here) or casts
// (−1: added, or moved to here): `object` casts rays against its surfaces alone, `rest` against
// the scene without it (at either place), `boxes` bound its surfaces.
struct ObjectChange {
  const RayCaster* object = nullptr;
  const RayCaster* rest = nullptr;
  std::vector<Box3> boxes;
  double sign = 1.0;
  const OccluderCulling* rest_occluders = nullptr;  // whole-pair culling by the rest (optional)
};

// The same correction as reshoot_receivers, from the difference alone: on the `flagged`
// receivers IM(l,R) ← IM(l,R) + Σ sign · ΔIM, ΔIM gathering only the light the object cuts
// and nothing else does (ObjectShadowCaster), refined relative to IM(l,R) as a delta shot's is,
// from what l sent at its latest shot at its meshes' scale. `whole` receivers (surfaces just
// added) are built whole. A gather through a change touches only the emitter parts whose
// segments meet the object's boxes, where a rebuild evaluates every emitter at every point of
// a patch in a shaft. Reflected light is then balanced as in reshoot_receivers. Returns the
// wall time in seconds.
double reshoot_difference(ImState& state, int l, const std::vector<char>& flagged,
                          std::span<const ObjectChange> changes,
                          const std::vector<char>& whole = {},
                          const EnergyConservation& conservation = {});

}  // namespace imrad
