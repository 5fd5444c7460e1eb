#include "solver/mesh/mesh_sum.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <unordered_map>

#include "solver/mesh/overlay_sum.hpp"
#include "solver/mesh/vertex_key.hpp"

namespace imrad {
namespace {

// Two trees that split a node differently (along their own discontinuities): summed on
// their overlay instead.
struct TreesSplitApart {};

class Summer {
 public:
  Summer(const InteractionMesh& a, const InteractionMesh& b)
      : meshes_{&a, &b},
        bands_(static_cast<std::size_t>(a.band_count())),
        out_(a.band_count(), a.normal()) {
    for (std::size_t k = 0; k < 2; ++k)
      for (std::size_t v = 0; v < meshes_[k]->vertex_count(); ++v)
        vertex_of_[k].emplace(vertex_key(meshes_[k]->vertex_position(static_cast<std::int32_t>(v))),
                              static_cast<std::int32_t>(v));
  }

  InteractionMesh run() {
    const std::size_t roots = meshes_[0]->root_count();
    for (std::size_t r = 0; r < roots; ++r) {
      const std::array<std::size_t, 2> cover{r, r};
      out_.add_node(vertex_ids(meshes_[0]->node_polygon(r), cover), 0, static_cast<int>(r));
    }
    out_.set_root_count(roots);
    for (std::size_t r = 0; r < roots; ++r)
      fill(static_cast<std::int32_t>(r), {r, r}, {true, true});
    out_.add_sample_points(meshes_[0]->sample_points() + meshes_[1]->sample_points());
    return std::move(out_);
  }

 private:
  // Mesh k's value at p, p a corner of a patch inside mesh k's node `cover`.
  void value_at(std::size_t k, std::size_t cover, const Vec3& p, std::span<double> out) const {
    const auto it = vertex_of_[k].find(vertex_key(p));
    if (it != vertex_of_[k].end()) {
      const auto values = meshes_[k]->vertex_values(it->second);
      for (std::size_t b = 0; b < bands_; ++b) out[b] = static_cast<double>(values[b]);
    } else {
      meshes_[k]->interpolate(cover, p, out);
    }
  }

  std::vector<std::int32_t> vertex_ids(const Polygon& polygon,
                                       const std::array<std::size_t, 2>& cover) {
    std::vector<std::int32_t> ids;
    std::vector<double> sum(bands_), one(bands_);
    for (const Vec3& p : polygon) {
      const VertexKey key = vertex_key(p);
      const auto it = out_vertex_.find(key);
      if (it != out_vertex_.end()) {
        ids.push_back(it->second);
        continue;
      }
      std::fill(sum.begin(), sum.end(), 0.0);
      for (std::size_t k = 0; k < 2; ++k) {
        value_at(k, cover[k], p, one);
        for (std::size_t b = 0; b < bands_; ++b) sum[b] += one[b];
      }
      const std::int32_t id = out_.add_vertex(p, sum);
      out_vertex_.emplace(key, id);
      ids.push_back(id);
    }
    return ids;
  }

  // node[k]: mesh k's node covering output node `index` (itself when exact[k]).
  void fill(std::int32_t index, const std::array<std::size_t, 2>& node,
            const std::array<bool, 2>& exact) {
    int split_by = -1;
    for (int k = 1; k >= 0; --k)
      if (exact[static_cast<std::size_t>(k)] && meshes_[static_cast<std::size_t>(k)]
                                                        ->node(node[static_cast<std::size_t>(k)])
                                                        .first_child >= 0)
        split_by = k;
    std::uint16_t samples = 0;
    for (std::size_t k = 0; k < 2; ++k)
      if (exact[k]) samples = std::max(samples, meshes_[k]->node(node[k]).samples);
    out_.set_samples(index, samples);
    if (split_by < 0) {
      set_flux_correction(index, node);
      return;
    }
    const InteractionMesh& by = *meshes_[static_cast<std::size_t>(split_by)];
    const auto first =
        static_cast<std::size_t>(by.node(node[static_cast<std::size_t>(split_by)]).first_child);
    const int depth = out_.node(static_cast<std::size_t>(index)).depth + 1;
    const int root = out_.node(static_cast<std::size_t>(index)).root;
    std::array<std::array<std::size_t, 2>, 2> child_node{node, node};
    std::array<std::array<bool, 2>, 2> child_exact{exact, exact};
    for (std::size_t k = 0; k < 2; ++k) {
      if (!exact[k]) continue;
      const auto& n = meshes_[k]->node(node[k]);
      if (n.first_child >= 0 && !splits_alike(by, first, *meshes_[k], n.first_child))
        throw TreesSplitApart{};
      for (std::size_t side = 0; side < 2; ++side) {
        if (n.first_child >= 0)
          child_node[side][k] = static_cast<std::size_t>(n.first_child) + side;
        else
          child_exact[side][k] = false;  // this tree stops here: its leaf covers the child
      }
    }
    std::array<std::int32_t, 2> child{};
    for (std::size_t side = 0; side < 2; ++side)
      child[side] =
          out_.add_node(vertex_ids(by.node_polygon(first + side), child_node[side]), depth, root);
    out_.set_children(index, child[0]);
    for (std::size_t side = 0; side < 2; ++side)
      fill(child[side], child_node[side], child_exact[side]);
  }

  static bool splits_alike(const InteractionMesh& a, std::size_t first_a, const InteractionMesh& b,
                           std::int32_t first_b) {
    for (std::size_t side = 0; side < 2; ++side) {
      const auto ia = a.node_vertex_ids(first_a + side);
      const auto ib = b.node_vertex_ids(static_cast<std::size_t>(first_b) + side);
      if (ia.size() != ib.size()) return false;
      for (std::size_t v = 0; v < ia.size(); ++v)
        if (a.vertex_position(ia[v]) != b.vertex_position(ib[v])) return false;
    }
    return true;
  }

  // A leaf's flux correction, so that its flux is the sum of the two meshes' over it: each
  // mesh's correction times its own reconstruction on its covering node, over the mean of
  // the values the leaf stores (which, at a corner inside a coarser patch, are that mesh's
  // computed value there, not its reconstruction).
  void set_flux_correction(std::int32_t index, const std::array<std::size_t, 2>& node) {
    const Polygon polygon = out_.node_polygon(static_cast<std::size_t>(index));
    std::vector<double> one(bands_);
    double corrected = 0.0, stored = 0.0;
    for (std::size_t k = 0; k < 2; ++k) {
      double mean = 0.0;
      for (const Vec3& p : polygon) {
        meshes_[k]->interpolate(node[k], p, one);
        for (double v : one) mean += v;
      }
      corrected += static_cast<double>(meshes_[k]->node(node[k]).flux_correction) * mean;
    }
    for (std::int32_t v : out_.node_vertex_ids(static_cast<std::size_t>(index)))
      for (float value : out_.vertex_values(v)) stored += static_cast<double>(value);
    if (stored > 0.0 && corrected > 0.0)
      out_.set_flux_correction(index, std::clamp(corrected / stored, 0.5, 2.0));
  }

  std::array<const InteractionMesh*, 2> meshes_;
  std::size_t bands_;
  std::array<std::unordered_map<VertexKey, std::int32_t, VertexKeyHash>, 2> vertex_of_;
  InteractionMesh out_;
  std::unordered_map<VertexKey, std::int32_t, VertexKeyHash> out_vertex_;
};

}  // namespace

InteractionMesh sum_meshes(const InteractionMesh& a, const InteractionMesh& b) {
  if (a.band_count() != b.band_count() || a.root_count() != b.root_count())
    throw std::invalid_argument("sum_meshes: the meshes cover different pieces or bands");
  try {
    return Summer(a, b).run();
  } catch (const TreesSplitApart&) {
    return sum_on_overlay(a, b);
  }
}

}  // namespace imrad
