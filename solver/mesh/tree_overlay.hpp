#pragma once
// The overlay of several trees IM(·,R) of one surface, node by node. Where the trees split a
// patch alike (the longest-edge rule, or one discontinuity line), the overlay's node is theirs;
// where they split it differently (each layer along its own discontinuities), the overlay
// cuts it by one tree's line and the others follow, covering the pieces with a larger node.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "solver/mesh/interaction_mesh.hpp"

namespace imrad {

struct OverlayCover {
  std::int64_t node = -1;  // the mesh's deepest node known to contain the overlay node; -1 none
  bool exact = false;      // that node is the overlay node itself
};

struct OverlayChildren {
  std::array<Polygon, 2> polygons;
  std::array<std::vector<OverlayCover>, 2> covers;
};

// How the overlay node `polygon` splits, or none for a leaf. `covers` (one per mesh) may
// move in place to the child that contains the whole polygon.
std::optional<OverlayChildren> overlay_split(const Polygon& polygon, const Vec3& normal,
                                             const std::vector<const InteractionMesh*>& meshes,
                                             std::vector<OverlayCover>& covers);

}  // namespace imrad
