#pragma once
// What the corrections of the ops share (solver/dynamic/*_change.cpp): scaling and counting a
// layer's meshes, finding a luminaire, re-shooting a layer whole or where an object can change
// its light, and bringing kept sky views up to a change of geometry.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "solver/dynamic/change.hpp"
#include "solver/geometry/shaft.hpp"
#include "solver/shooting/im_state.hpp"
#include "solver/shooting/partial_reshoot.hpp"
#include "solver/shooting/shooting.hpp"
#include "solver/stats.hpp"

namespace imrad::change_support {

// Scales IM(l,R) for every R per band (the correction of §3.1). Returns the meshes scaled.
int scale_layer_meshes(ImState& state, int l, const std::vector<double>& factors);
int count_meshes(const ImState& state, int l);
// The layer of the luminaire `name`, and its index there. Throws std::invalid_argument.
int luminaire_layer(const ImState& state, const std::string& name, std::size_t& index);
// Recomputes IM(l,·) at the final threshold (§3.2): the layer's old meshes are deleted.
int reshoot(ImState& state, int l);
bool has_portal(const ImState& state, std::span<const int> surfaces);
// A geometry change's correction for layer l (§3.3); see the definition. Returns the meshes
// corrected.
int reshoot_around(ImState& state, int l, std::span<const Box3> object, std::span<const int> added,
                   std::span<const ObjectChange> changes, bool portals_change,
                   const ShootingOptions& options);
// The active surfaces' pieces, those of `surfaces` alone (`only`) or all but them.
std::vector<Polygon> blocker_pieces(const ImState& state, std::span<const int> surfaces, bool only);
// Brings the kept sky views up to a change of geometry (see the definition).
void refresh_sky_views(ImState& state, std::span<const Box3> object, bool portals_change);
// Of `surfaces`, those whose back the object (a caster of its surfaces alone) does not close.
std::vector<int> surfaces_with_open_backs(const ImState& state, std::span<const int> surfaces,
                                          const RayCaster& object);
// The layers other than l whose light l received, and so shadowed.
std::vector<int> layers_lighting(const ImState& state, int l);

}  // namespace imrad::change_support
