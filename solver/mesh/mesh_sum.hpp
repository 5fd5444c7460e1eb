#pragma once
// IM + ΔIM on one surface: a mesh of the light a layer sent before plus one of what it sends
// more (or less) since, as one interaction mesh. Both trees split by the same geometric rule,
// so the sum's tree is the union of their nodes; a vertex takes each mesh's value there (its
// own vertex's value where it has one, else interpolated on its patch covering the point).
#include "solver/mesh/interaction_mesh.hpp"

namespace imrad {

// Throws std::invalid_argument when the meshes do not cover the same pieces or bands.
InteractionMesh sum_meshes(const InteractionMesh& a, const InteractionMesh& b);

}  // namespace imrad
