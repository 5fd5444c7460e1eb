#include "solver/mesh/union_mesh.hpp"

#include "solver/mesh/tree_overlay.hpp"

namespace imrad {
namespace {

struct Builder {
  const Vec3& normal;
  const std::vector<const InteractionMesh*>& meshes;
  int bands;
  bool flux_corrected;
  UnionTree& tree;

  // covers[k]: mesh k's node containing node `index` (tree_overlay).
  void fill(std::size_t index, std::vector<OverlayCover> covers) {
    std::optional<OverlayChildren> children =
        overlay_split(tree.nodes[index].polygon, normal, meshes, covers);
    if (!children) {
      make_leaf(index, covers);
      return;
    }
    const auto first = static_cast<std::int32_t>(tree.nodes.size());
    const int depth = tree.nodes[index].depth + 1;
    tree.nodes[index].first_child = first;
    for (std::size_t side = 0; side < 2; ++side)
      tree.nodes.push_back(UnionNode{std::move(children->polygons[side]), depth, -1, 0, {}});
    for (std::size_t side = 0; side < 2; ++side)
      fill(static_cast<std::size_t>(first) + side, std::move(children->covers[side]));
  }

  void make_leaf(std::size_t index, const std::vector<OverlayCover>& covers) {
    UnionNode& leaf = tree.nodes[index];
    const std::size_t nv = leaf.polygon.size();
    const auto nb = static_cast<std::size_t>(bands);
    leaf.values.assign(meshes.size() * nv * nb, 0.0);
    std::vector<double> out(nb);
    for (std::size_t k = 0; k < meshes.size(); ++k) {
      if (covers[k].node < 0) continue;
      const auto node = static_cast<std::size_t>(covers[k].node);
      if (covers[k].exact) leaf.samples += meshes[k]->node(node).samples;
      const double factor =
          flux_corrected ? static_cast<double>(meshes[k]->node(node).flux_correction) : 1.0;
      for (std::size_t v = 0; v < nv; ++v) {
        meshes[k]->interpolate(node, leaf.polygon[v], out);
        for (std::size_t b = 0; b < nb; ++b) leaf.values[(k * nv + v) * nb + b] = factor * out[b];
      }
    }
  }
};

}  // namespace

void UnionTree::sum_at_vertex(const UnionNode& node, std::size_t v, std::span<double> out) const {
  const std::size_t nv = node.polygon.size();
  const auto nb = static_cast<std::size_t>(bands);
  for (std::size_t b = 0; b < nb; ++b) out[b] = 0.0;
  for (std::size_t k = 0; k < mesh_count; ++k)
    for (std::size_t b = 0; b < nb; ++b) out[b] += node.values[(k * nv + v) * nb + b];
}

UnionTree build_union_tree(const std::vector<Polygon>& pieces, const Vec3& normal,
                           const std::vector<const InteractionMesh*>& meshes, int bands,
                           bool flux_corrected) {
  UnionTree tree;
  tree.root_count = pieces.size();
  tree.mesh_count = meshes.size();
  tree.bands = bands;
  for (const Polygon& p : pieces) tree.nodes.push_back(UnionNode{p, 0, -1, 0, {}});
  Builder builder{normal, meshes, bands, flux_corrected, tree};
  for (std::size_t r = 0; r < pieces.size(); ++r) {
    std::vector<OverlayCover> covers(meshes.size());
    for (std::size_t k = 0; k < meshes.size(); ++k)
      if (meshes[k] != nullptr && r < meshes[k]->root_count())
        covers[k] = OverlayCover{static_cast<std::int64_t>(r), true};
    builder.fill(r, std::move(covers));
  }
  return tree;
}

void for_each_union_leaf(const std::vector<Polygon>& pieces, const Vec3& normal,
                         const std::vector<const InteractionMesh*>& meshes, int bands,
                         const std::function<void(const UnionLeaf&)>& visit, bool flux_corrected) {
  const UnionTree tree = build_union_tree(pieces, normal, meshes, bands, flux_corrected);
  for (const UnionNode& n : tree.nodes)
    if (n.first_child < 0) visit(UnionLeaf{n.polygon, n.depth, n.samples, n.values});
}

}  // namespace imrad
