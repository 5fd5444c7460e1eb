#pragma once
// The parts every shot is made of (whole shots, delta shots, partial re-shoots after a
// change): IM(l,R) built per receiver in parallel, the energy balance of reflected light, the
// residues after a shot. Internal to solver/shooting.
#include <functional>
#include <memory>
#include <vector>

#include "solver/mesh/mesh_builder.hpp"
#include "solver/raycast/object_shadow_caster.hpp"
#include "solver/shooting/emitter_sources.hpp"
#include "solver/shooting/im_state.hpp"
#include "solver/shooting/shooting.hpp"

namespace imrad {

struct ReceiverOutcome {
  std::unique_ptr<InteractionMesh> mesh;
  MeshBuildCounters build;
  CullCounters cull;
  std::uint64_t rays = 0;
};

// A re-shoot after a change of geometry: IM(layer,R) is rebuilt from the old one, keeping the
// patches `unchanged` accepts.
struct Rebuild {
  int layer = -1;
  std::function<bool(std::size_t receiver, const Polygon&)> unchanged;
};

// A gather of only the light an object changes: its visibility, and the whole-pair culling
// of the scene without it (null: none; the object itself may be what hides a pair).
struct ThroughObject {
  const ObjectShadowCaster* rays = nullptr;
  const OccluderCulling* occluders = nullptr;
};

// IM(l,R) built from `sources` for every active receiver (`absolute_floor_lux` per receiver,
// empty: none); counters summed into stats in receiver order, so totals do not depend on
// scheduling. `only` (non-empty): the receivers to build for, the others get none.
// `rebuild`: the old IM(layer,R) keeps the patches it accepts. `through`: only the light the
// object changes, a ΔIM.
std::vector<ReceiverOutcome> build_meshes(ImState& state, const EmitterSet& sources,
                                          double threshold,
                                          const std::vector<double>& absolute_floor_lux = {},
                                          const std::vector<char>& only = {},
                                          const Rebuild* rebuild = nullptr,
                                          const ThroughObject* through = nullptr);

// After layer l shot: res(l,R) everywhere, res(·,R) for R in l (RM just copied).
void update_residues_after_shot(ImState& state, int l);

// What the receivers got of a shot (photometric lm, signed).
double outcomes_flux_lm(const ImState& state, const std::vector<ReceiverOutcome>& outcomes);

// What of a shot of these sources leaves the scene (photometric lm, measured by rays:
// escape_estimate.hpp); counts the rays. 0 for natural light, whose flux is defined as what
// the surfaces receive of it.
double escaped_flux_lm(ImState& state, const EmitterSet& sources, int rays_per_leaf);

// The factor that makes what the receivers got (`received_lm`) what the layer sent minus what
// escaped (`escaped_lm`, EnergyConservation); 1 when refused. A delta shot's quantities are signed:
// its sent flux must not be a near-cancellation (a sun patch gone here, come there), where the
// ratio means nothing.
double balance_factor(ImState& state, const EmitterSet& sources, double sent_lm, double received_lm,
                      double escaped_lm, const EnergyConservation& conservation);

// Rescales a reflected shot's meshes by balance_factor. Returns the factor applied.
double conserve_energy(ImState& state, const EmitterSet& sources, double sent_lm,
                       double received_lm, double escaped_lm,
                       const EnergyConservation& conservation,
                       std::vector<ReceiverOutcome>& outcomes);

// Whether a shot of these sources is direct light (not rescaled by EnergyConservation).
bool direct_light(const EmitterSet& sources);

// What the surfaces received of layer l (photometric lm): a natural light layer's flux.
double received_flux_lm(const ImState& state, int l);

}  // namespace imrad
