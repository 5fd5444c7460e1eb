#pragma once
// IM(E,R): the illuminance on receiving input surface R due to emitting layer E, stored as a
// forest of binary trees of patches (one root per convex piece of R) with per-band
// illuminance at the patch vertices (paper §2.1–2.2). No links, no emitter subdivision.
#include <cstdint>
#include <functional>
#include <span>
#include <utility>
#include <vector>

#include "solver/geometry/polygon.hpp"

namespace imrad {

class InteractionMesh {
 public:
  struct Node {
    std::int32_t first_child = -1;   // children are first_child and first_child + 1; -1 = leaf
    std::int32_t vertex_offset = 0;  // into node_vertices
    std::uint16_t vertex_count = 0;
    std::uint8_t depth = 0;
    std::uint8_t root = 0;      // index of the convex piece this node lies in (< 256 pieces)
    std::uint16_t samples = 0;  // extra sample points evaluated for this node's criterion
    // Leaves: mean of the computed sample values over the mean of their linear
    // interpolation. A linear reconstruction of a curved field is biased (low where the light
    // is concave); the samples the criterion computed anyway measure by how much, and the
    // patch's flux is its vertex mean times this factor.
    float flux_correction = 1.0f;
  };

  InteractionMesh() = default;
  InteractionMesh(int band_count, const Vec3& normal) : bands_(band_count), normal_(normal) {}

  int band_count() const { return bands_; }
  const Vec3& normal() const { return normal_; }
  std::size_t root_count() const { return root_count_; }
  std::span<const Node> nodes() const { return nodes_; }
  const Node& node(std::size_t i) const { return nodes_[i]; }

  // Building (mesh_builder): vertices first, then nodes referring to them.
  std::int32_t add_vertex(const Vec3& position, std::span<const double> band_values);
  std::int32_t add_node(std::span<const std::int32_t> vertex_ids, int depth, int root);
  void set_children(std::int32_t node, std::int32_t first_child);
  void set_samples(std::int32_t node, int samples) {
    nodes_[static_cast<std::size_t>(node)].samples = static_cast<std::uint16_t>(samples);
  }
  void set_flux_correction(std::int32_t node, double factor) {
    nodes_[static_cast<std::size_t>(node)].flux_correction = static_cast<float>(factor);
  }
  void set_root_count(std::size_t n) { root_count_ = n; }
  void add_sample_points(std::uint64_t n) { sample_points_ += n; }

  // Queries.
  Polygon node_polygon(std::size_t node) const;
  std::span<const std::int32_t> node_vertex_ids(std::size_t node) const;
  const Vec3& vertex_position(std::int32_t v) const {
    return positions_[static_cast<std::size_t>(v)];
  }
  std::span<const float> vertex_values(std::int32_t v) const;
  // Per-band illuminance interpolated at a point of node `node` (Wachspress coordinates,
  // linear on triangles): the reconstruction the refinement criterion compares against.
  void interpolate(std::size_t node, const Vec3& point, std::span<double> out_bands) const;
  // Deepest node containing the point, starting from a root (or from `start`).
  std::size_t find_leaf(std::size_t start, const Vec3& point) const;
  void for_each_leaf(const std::function<void(std::size_t)>& visit) const;
  // ∫ E dA over R per band (lm, per band), exact for the piecewise-linear reconstruction on
  // triangles, by a centroid fan on larger patches.
  void integrate(std::span<double> out_flux_bands) const;
  void scale(std::span<const double> band_factors);
  // Vertex values below zero set to zero (a difference subtracted from an interpolated value
  // can undershoot where the light is all gone).
  void clamp_to_non_negative();

  std::uint64_t sample_points() const { return sample_points_; }
  std::size_t leaf_count() const;
  std::size_t vertex_count() const { return positions_.size(); }
  std::uint64_t patch_bytes() const;
  std::uint64_t vertex_bytes() const;

  // Raw parts, for saving and loading a solver state (io/state). The constructor takes them
  // as these accessors give them; the caller has checked their consistency (vertex ids in
  // range, children after their parent, values = vertices × bands).
  std::span<const std::int32_t> node_vertices() const { return node_vertices_; }
  std::span<const Vec3> positions() const { return positions_; }
  std::span<const float> values() const { return values_; }
  InteractionMesh(int band_count, const Vec3& normal, std::size_t root_count,
                  std::vector<Node> nodes, std::vector<std::int32_t> node_vertices,
                  std::vector<Vec3> positions, std::vector<float> values,
                  std::uint64_t sample_points)
      : bands_(band_count),
        normal_(normal),
        root_count_(root_count),
        nodes_(std::move(nodes)),
        node_vertices_(std::move(node_vertices)),
        positions_(std::move(positions)),
        values_(std::move(values)),
        sample_points_(sample_points) {}

 private:
  int bands_ = 1;
  Vec3 normal_ = Vec3::UnitZ();
  std::size_t root_count_ = 0;
  std::vector<Node> nodes_;
  std::vector<std::int32_t> node_vertices_;
  std::vector<Vec3> positions_;
  std::vector<float> values_;  // positions_.size() × bands_
  std::uint64_t sample_points_ = 0;
};

// Generalised barycentric (Wachspress) weights of a point in a convex polygon: linear
// precision, exact barycentric coordinates on triangles. `weights` has polygon.size() entries.
void wachspress_weights(const Polygon& polygon, const Vec3& normal, const Vec3& point,
                        std::span<double> weights);

}  // namespace imrad
