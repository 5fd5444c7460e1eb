#pragma once
// The union of the trees IM(·,R) of one surface: their overlay (tree_overlay.hpp), which is the
// set of nodes present in any tree where they split alike. Its leaves carry every mesh's
// illuminance interpolated from that mesh's own (possibly coarser) patch.
#include <cstdint>
#include <functional>
#include <vector>

#include "solver/mesh/interaction_mesh.hpp"

namespace imrad {

struct UnionNode {
  Polygon polygon;
  int depth = 0;
  std::int32_t first_child = -1;  // children first_child, first_child + 1; -1 = leaf
  int samples = 0;                // leaves: extra samples of the trees whose leaf is this node
  // Leaves only: values[(k × vertices + v) × bands + b] = mesh k's illuminance at vertex v
  // (0 where mesh k is null).
  std::vector<double> values;
};

struct UnionTree {
  std::vector<UnionNode> nodes;  // roots first (one per convex piece), children in pairs
  std::size_t root_count = 0;
  std::size_t mesh_count = 0;
  int bands = 1;

  // Per-band sum over meshes at vertex v of leaf `node`.
  void sum_at_vertex(const UnionNode& node, std::size_t v, std::span<double> out) const;
};

// With `flux_corrected`, leaf values carry each mesh leaf's flux correction (for fluxes and
// emission); without, they are the meshes' linear reconstruction (for display).
UnionTree build_union_tree(const std::vector<Polygon>& pieces, const Vec3& normal,
                           const std::vector<const InteractionMesh*>& meshes, int bands,
                           bool flux_corrected = false);

struct UnionLeaf {
  const Polygon& polygon;
  int depth;
  int samples;
  const std::vector<double>& values;  // as UnionNode::values
};

void for_each_union_leaf(const std::vector<Polygon>& pieces, const Vec3& normal,
                         const std::vector<const InteractionMesh*>& meshes, int bands,
                         const std::function<void(const UnionLeaf&)>& visit,
                         bool flux_corrected = false);

}  // namespace imrad
