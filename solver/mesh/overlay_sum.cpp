#include "solver/mesh/overlay_sum.hpp"

#include <algorithm>

#include "solver/mesh/tree_overlay.hpp"

namespace imrad {
namespace {

class OverlaySummer {
 public:
  OverlaySummer(const InteractionMesh& a, const InteractionMesh& b)
      : meshes_{&a, &b},
        bands_(static_cast<std::size_t>(a.band_count())),
        out_(a.band_count(), a.normal()) {}

  InteractionMesh run() {
    const std::size_t roots = meshes_[0]->root_count();
    std::vector<std::vector<OverlayCover>> covers;
    for (std::size_t r = 0; r < roots; ++r) {
      covers.push_back({OverlayCover{static_cast<std::int64_t>(r), true},
                        OverlayCover{static_cast<std::int64_t>(r), true}});
      out_.add_node(vertices(meshes_[0]->node_polygon(r), covers.back()), 0, static_cast<int>(r));
    }
    out_.set_root_count(roots);
    for (std::size_t r = 0; r < roots; ++r)
      fill(static_cast<std::int32_t>(r), meshes_[0]->node_polygon(r), std::move(covers[r]));
    out_.add_sample_points(meshes_[0]->sample_points() + meshes_[1]->sample_points());
    return std::move(out_);
  }

 private:
  // Corners of one node, each the sum of both meshes' reconstructions there.
  std::vector<std::int32_t> vertices(const Polygon& polygon,
                                     const std::vector<OverlayCover>& covers) {
    std::vector<std::int32_t> ids;
    std::vector<double> sum(bands_), one(bands_);
    for (const Vec3& p : polygon) {
      std::fill(sum.begin(), sum.end(), 0.0);
      for (std::size_t k = 0; k < 2; ++k) {
        meshes_[k]->interpolate(static_cast<std::size_t>(covers[k].node), p, one);
        for (std::size_t b = 0; b < bands_; ++b) sum[b] += one[b];
      }
      ids.push_back(out_.add_vertex(p, sum));
    }
    return ids;
  }

  void fill(std::int32_t index, const Polygon& polygon, std::vector<OverlayCover> covers) {
    std::optional<OverlayChildren> children =
        overlay_split(polygon, out_.normal(), meshes_, covers);
    std::uint16_t samples = 0;
    for (std::size_t k = 0; k < 2; ++k)
      if (covers[k].exact)
        samples =
            std::max(samples, meshes_[k]->node(static_cast<std::size_t>(covers[k].node)).samples);
    out_.set_samples(index, samples);
    if (!children) {
      set_flux_correction(index, polygon, covers);
      return;
    }
    const int depth = out_.node(static_cast<std::size_t>(index)).depth + 1;
    const int root = out_.node(static_cast<std::size_t>(index)).root;
    std::array<std::int32_t, 2> child{};
    for (std::size_t side = 0; side < 2; ++side)
      child[side] =
          out_.add_node(vertices(children->polygons[side], children->covers[side]), depth, root);
    out_.set_children(index, child[0]);
    for (std::size_t side = 0; side < 2; ++side)
      fill(child[side], children->polygons[side], std::move(children->covers[side]));
  }

  // As Summer's: each mesh's correction times its reconstruction, over the stored values.
  void set_flux_correction(std::int32_t index, const Polygon& polygon,
                           const std::vector<OverlayCover>& covers) {
    std::vector<double> one(bands_);
    double corrected = 0.0, stored = 0.0;
    for (std::size_t k = 0; k < 2; ++k) {
      const auto node = static_cast<std::size_t>(covers[k].node);
      double mean = 0.0;
      for (const Vec3& p : polygon) {
        meshes_[k]->interpolate(node, p, one);
        for (double v : one) mean += v;
      }
      corrected += static_cast<double>(meshes_[k]->node(node).flux_correction) * mean;
    }
    for (std::int32_t v : out_.node_vertex_ids(static_cast<std::size_t>(index)))
      for (float value : out_.vertex_values(v)) stored += static_cast<double>(value);
    if (stored > 0.0 && corrected > 0.0)
      out_.set_flux_correction(index, std::clamp(corrected / stored, 0.5, 2.0));
  }

  std::vector<const InteractionMesh*> meshes_;
  std::size_t bands_;
  InteractionMesh out_;
};

}  // namespace

InteractionMesh sum_on_overlay(const InteractionMesh& a, const InteractionMesh& b) {
  return OverlaySummer(a, b).run();
}

}  // namespace imrad
