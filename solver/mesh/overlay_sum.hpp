#pragma once
// IM + ΔIM for two trees that split some patch differently (each along its own
// discontinuity lines): the sum's tree is their overlay (tree_overlay.hpp), each node with
// corners of its own, valued by both meshes' reconstructions on their covering nodes.
#include "solver/mesh/interaction_mesh.hpp"

namespace imrad {

InteractionMesh sum_on_overlay(const InteractionMesh& a, const InteractionMesh& b);

}  // namespace imrad
