#include "solver/mesh/interaction_mesh.hpp"

#include <algorithm>

#include <cmath>

#include "solver/geometry/polygon_split.hpp"

namespace imrad {

std::int32_t InteractionMesh::add_vertex(const Vec3& position,
                                         std::span<const double> band_values) {
  positions_.push_back(position);
  for (int b = 0; b < bands_; ++b)
    values_.push_back(static_cast<float>(band_values[static_cast<std::size_t>(b)]));
  return static_cast<std::int32_t>(positions_.size() - 1);
}

std::int32_t InteractionMesh::add_node(std::span<const std::int32_t> vertex_ids, int depth,
                                       int root) {
  Node n;
  n.vertex_offset = static_cast<std::int32_t>(node_vertices_.size());
  n.vertex_count = static_cast<std::uint16_t>(vertex_ids.size());
  n.depth = static_cast<std::uint8_t>(std::min(depth, 255));
  n.root = static_cast<std::uint8_t>(root);
  node_vertices_.insert(node_vertices_.end(), vertex_ids.begin(), vertex_ids.end());
  nodes_.push_back(n);
  return static_cast<std::int32_t>(nodes_.size() - 1);
}

void InteractionMesh::set_children(std::int32_t node, std::int32_t first_child) {
  nodes_[static_cast<std::size_t>(node)].first_child = first_child;
}

std::span<const std::int32_t> InteractionMesh::node_vertex_ids(std::size_t node) const {
  const Node& n = nodes_[node];
  return {node_vertices_.data() + n.vertex_offset, n.vertex_count};
}

Polygon InteractionMesh::node_polygon(std::size_t node) const {
  Polygon p;
  for (std::int32_t v : node_vertex_ids(node)) p.push_back(positions_[static_cast<std::size_t>(v)]);
  return p;
}

std::span<const float> InteractionMesh::vertex_values(std::int32_t v) const {
  return {values_.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(bands_),
          static_cast<std::size_t>(bands_)};
}

void wachspress_weights(const Polygon& polygon, const Vec3& normal, const Vec3& point,
                        std::span<double> weights) {
  const std::size_t m = polygon.size();
  const double scale = polygon_diameter(polygon);
  const double tiny = 1e-14 * scale * scale;
  // A point on an edge: linear interpolation along that edge (the Wachspress limit).
  for (std::size_t i = 0; i < m; ++i) {
    const Vec3& a = polygon[i];
    const Vec3& b = polygon[(i + 1) % m];
    if (std::abs(signed_area(point, a, b, normal)) <= tiny * 10.0) {
      const double length2 = (b - a).squaredNorm();
      const double t = length2 > 0.0 ? std::clamp((point - a).dot(b - a) / length2, 0.0, 1.0) : 0.0;
      // Only if the point is actually between a and b (not on the edge's line elsewhere).
      if ((a + t * (b - a) - point).squaredNorm() <= 1e-16 * scale * scale + 1e-30) {
        for (double& w : weights) w = 0.0;
        weights[i] = 1.0 - t;
        weights[(i + 1) % m] = t;
        return;
      }
    }
  }
  double total = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const Vec3& prev = polygon[(i + m - 1) % m];
    const Vec3& cur = polygon[i];
    const Vec3& next = polygon[(i + 1) % m];
    const double corner = signed_area(prev, cur, next, normal);
    const double a_prev = signed_area(point, prev, cur, normal);
    const double a_next = signed_area(point, cur, next, normal);
    const double w = corner / (a_prev * a_next);
    weights[i] = w;
    total += w;
  }
  for (double& w : weights) w /= total;
}

void InteractionMesh::interpolate(std::size_t node, const Vec3& point,
                                  std::span<double> out_bands) const {
  // Scratch per thread: interpolation runs for every vertex of every union leaf and probe.
  thread_local Polygon polygon;
  thread_local std::vector<double> weights;
  polygon.clear();
  for (std::int32_t v : node_vertex_ids(node))
    polygon.push_back(positions_[static_cast<std::size_t>(v)]);
  weights.resize(polygon.size());
  wachspress_weights(polygon, normal_, point, weights);
  for (int b = 0; b < bands_; ++b) out_bands[static_cast<std::size_t>(b)] = 0.0;
  const auto ids = node_vertex_ids(node);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto values = vertex_values(ids[k]);
    for (int b = 0; b < bands_; ++b)
      out_bands[static_cast<std::size_t>(b)] +=
          weights[k] * static_cast<double>(values[static_cast<std::size_t>(b)]);
  }
}

std::size_t InteractionMesh::find_leaf(std::size_t start, const Vec3& point) const {
  std::size_t current = start;
  while (nodes_[current].first_child >= 0) {
    const auto first = static_cast<std::size_t>(nodes_[current].first_child);
    const Polygon a = node_polygon(first);
    const Polygon b = node_polygon(first + 1);
    // Pick the child the point is deeper inside (robust on the cut line).
    auto margin = [&](const Polygon& p) {
      double worst = 1e300;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 edge = p[(i + 1) % p.size()] - p[i];
        const double length = edge.norm();
        if (length == 0.0) continue;
        worst = std::min(worst, normal_.cross(edge).dot(point - p[i]) / length);
      }
      return worst;
    };
    current = margin(a) >= margin(b) ? first : first + 1;
  }
  return current;
}

void InteractionMesh::for_each_leaf(const std::function<void(std::size_t)>& visit) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].first_child < 0) visit(i);
}

std::size_t InteractionMesh::leaf_count() const {
  std::size_t count = 0;
  for (const Node& n : nodes_) count += n.first_child < 0 ? 1 : 0;
  return count;
}

void InteractionMesh::integrate(std::span<double> out_flux_bands) const {
  for (int b = 0; b < bands_; ++b) out_flux_bands[static_cast<std::size_t>(b)] = 0.0;
  std::vector<double> centre(static_cast<std::size_t>(bands_));
  for_each_leaf([&](std::size_t leaf) {
    const auto ids = node_vertex_ids(leaf);
    const Polygon polygon = node_polygon(leaf);
    const auto correction = static_cast<double>(nodes_[leaf].flux_correction);
    if (ids.size() == 3) {
      const double area = correction * polygon_area(polygon);
      for (int b = 0; b < bands_; ++b) {
        double sum = 0.0;
        for (std::int32_t v : ids)
          sum += static_cast<double>(vertex_values(v)[static_cast<std::size_t>(b)]);
        out_flux_bands[static_cast<std::size_t>(b)] += area * sum / 3.0;
      }
      return;
    }
    // Fan of triangles around the vertex centroid, its value interpolated.
    Vec3 c = Vec3::Zero();
    for (const Vec3& v : polygon) c += v;
    c /= static_cast<double>(polygon.size());
    interpolate(leaf, c, centre);
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const std::size_t k1 = (k + 1) % ids.size();
      const double area = correction * signed_area(c, polygon[k], polygon[k1], normal_);
      for (int b = 0; b < bands_; ++b) {
        const auto sb = static_cast<std::size_t>(b);
        out_flux_bands[sb] += area *
                              (centre[sb] + static_cast<double>(vertex_values(ids[k])[sb]) +
                               static_cast<double>(vertex_values(ids[k1])[sb])) /
                              3.0;
      }
    }
  });
}

void InteractionMesh::scale(std::span<const double> band_factors) {
  for (std::size_t i = 0; i < values_.size(); ++i)
    values_[i] = static_cast<float>(static_cast<double>(values_[i]) *
                                    band_factors[i % static_cast<std::size_t>(bands_)]);
}

void InteractionMesh::clamp_to_non_negative() {
  for (float& v : values_) v = std::max(v, 0.0F);
}

std::uint64_t InteractionMesh::patch_bytes() const {
  return nodes_.size() * sizeof(Node) + node_vertices_.size() * sizeof(std::int32_t);
}

std::uint64_t InteractionMesh::vertex_bytes() const {
  return positions_.size() * sizeof(Vec3) + values_.size() * sizeof(float);
}

}  // namespace imrad
