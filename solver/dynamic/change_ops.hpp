#pragma once
// Dynamic changes on a solved state (paper §3): a correction of the meshes the change
// concerns, then propagation by further shooting to convergence.
//  - reflectance, flux: scale IM(L,·) (paper §3.1, "fast changes");
//  - spectrum, photometry, aim, sun, sky: recompute IM(L,·) of the changed layer (§3.2);
//  - remove: drop IM(L,·) and the meshes on L, re-shoot the layers that lit L (§3.3);
//  - add: the layers that have shot and whose light reaches the new surfaces re-shoot (the
//    light on them, their shadows) (§3.3);
//  - move: remove + add of the layer's surfaces, transformed.
#include "solver/dynamic/change.hpp"
#include "solver/shooting/shooting.hpp"
#include "solver/stats.hpp"

namespace imrad {

// Applies `change` (validated by io): times it, corrects (change_corrections.hpp, one
// overload per op) and propagates. Throws std::invalid_argument for what
// this version cannot apply (a move of a layer with luminaires, a colour in a grey state).
ChangeStats apply_change(ImState& state, const Change& change, const ShootingOptions& options);

}  // namespace imrad
