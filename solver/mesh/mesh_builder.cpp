#include "solver/mesh/mesh_builder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "solver/geometry/polygon_split.hpp"
#include "solver/mesh/vertex_key.hpp"

namespace imrad {
namespace {

double radical_inverse(unsigned index, unsigned base) {
  double result = 0.0, f = 1.0 / base;
  while (index > 0) {
    result += f * (index % base);
    index /= base;
    f /= base;
  }
  return result;
}

struct Sample {
  Vec3 position;
  double lux;  // photometric value computed directly
};

struct Pending {
  std::int32_t node;
  Polygon polygon;
  std::vector<Sample> samples;  // inherited from the parent, reused (paper §2.2)
  double dark_floor_lux;
  std::int32_t old_node = -1;  // a rebuild: the node of the old mesh with this polygon
  bool kept = false;           // a rebuild: the old node's subtree is copied as it is
};

class Builder {
 public:
  Builder(const Vec3& normal, PointIlluminance& source, const RefinementSettings& settings,
          MeshBuildCounters& counters)
      : normal_(normal),
        source_(source),
        settings_(settings),
        counters_(counters),
        bands_(source.band_count()),
        mesh_(bands_, normal) {}

  // A rebuild keeps the subtrees of `old` whose polygons `unchanged` accepts.
  void rebuild_from(const InteractionMesh& old,
                    const std::function<bool(const Polygon&)>& unchanged) {
    old_ = &old;
    unchanged_ = &unchanged;
  }

  InteractionMesh run(const std::vector<Polygon>& pieces) {
    std::vector<Pending> roots;
    for (std::size_t r = 0; r < pieces.size(); ++r) {
      const std::int32_t old_root =
          old_ && r < old_->root_count() ? static_cast<std::int32_t>(r) : -1;
      const bool keep = keeps(old_root, pieces[r]);
      const auto ids = keep ? copy_vertices(old_root) : vertices_for(pieces[r]);
      mesh_.add_node(ids, 0, static_cast<int>(r));
      roots.push_back(Pending{static_cast<std::int32_t>(r), pieces[r], {}, -1.0, old_root, keep});
    }
    mesh_.set_root_count(pieces.size());
    for (Pending& root : roots) process_subtree(std::move(root));
    counters_.nodes += mesh_.nodes().size();
    return std::move(mesh_);
  }

 private:
  double photometric(std::span<const double> bands) const {
    double lux = 0.0;
    for (int b = 0; b < bands_; ++b)
      lux += settings_.photopic_weights[static_cast<std::size_t>(b)] *
             bands[static_cast<std::size_t>(b)];
    return lux;
  }

  // Vertex ids of a polygon, computing the illuminance of vertices not seen before.
  std::vector<std::int32_t> vertices_for(const Polygon& polygon) {
    std::vector<std::int32_t> ids(polygon.size(), -1);
    std::vector<Vec3> fresh;
    std::vector<std::size_t> fresh_index;
    Vec3 centre = Vec3::Zero();
    for (const Vec3& v : polygon) centre += v;
    centre /= static_cast<double>(polygon.size());
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const auto it = cache_.find(vertex_key(polygon[i]));
      if (it != cache_.end()) {
        ids[i] = it->second;
      } else {
        fresh.push_back(polygon[i]);
        fresh_index.push_back(i);
      }
    }
    if (!fresh.empty()) {
      std::vector<Vec3> inset(fresh.size());
      for (std::size_t k = 0; k < fresh.size(); ++k) {
        const Vec3 inward = centre - fresh[k];
        const double length = inward.norm();
        inset[k] = length > 0.0 ? Vec3(fresh[k] + std::min(settings_.vertex_inset_m, 0.5 * length) *
                                                      inward / length)
                                : fresh[k];
      }
      std::vector<double> values(fresh.size() * static_cast<std::size_t>(bands_));
      source_.evaluate(inset, values);
      counters_.evaluations += fresh.size();
      for (std::size_t k = 0; k < fresh.size(); ++k) {
        const std::int32_t id = mesh_.add_vertex(
            fresh[k], std::span<const double>(values.data() + k * static_cast<std::size_t>(bands_),
                                              static_cast<std::size_t>(bands_)));
        cache_.emplace(vertex_key(fresh[k]), id);
        ids[fresh_index[k]] = id;
      }
    }
    return ids;
  }

  // Whether the old node (of the same polygon, -1: none) is kept with its subtree.
  bool keeps(std::int32_t old_node, const Polygon& polygon) const {
    return old_node >= 0 &&
           old_->node(static_cast<std::size_t>(old_node)).vertex_count == polygon.size() &&
           (*unchanged_)(polygon);
  }

  // Vertex ids of an old node's polygon, with the old mesh's values.
  std::vector<std::int32_t> copy_vertices(std::int32_t old_node) {
    std::vector<std::int32_t> ids;
    std::vector<double> values(static_cast<std::size_t>(bands_));
    for (std::int32_t v : old_->node_vertex_ids(static_cast<std::size_t>(old_node))) {
      const Vec3& position = old_->vertex_position(v);
      const auto it = cache_.find(vertex_key(position));
      if (it != cache_.end()) {
        ids.push_back(it->second);
        continue;
      }
      const auto old_values = old_->vertex_values(v);
      std::copy(old_values.begin(), old_values.end(), values.begin());
      const std::int32_t id = mesh_.add_vertex(position, values);
      cache_.emplace(vertex_key(position), id);
      ids.push_back(id);
    }
    return ids;
  }

  // A kept node: the old node's criterion data and children, copied (depth first, as built).
  void copy_kept(const Pending& p, std::vector<Pending>& stack) {
    const InteractionMesh::Node& o = old_->node(static_cast<std::size_t>(p.old_node));
    mesh_.set_samples(p.node, o.samples);
    mesh_.set_flux_correction(p.node, static_cast<double>(o.flux_correction));
    if (o.first_child < 0) return;
    const int depth = mesh_.node(static_cast<std::size_t>(p.node)).depth + 1;
    const int root = mesh_.node(static_cast<std::size_t>(p.node)).root;
    const auto ids_a = copy_vertices(o.first_child);
    const auto ids_b = copy_vertices(o.first_child + 1);
    const std::int32_t a = mesh_.add_node(ids_a, depth, root);
    const std::int32_t b = mesh_.add_node(ids_b, depth, root);
    mesh_.set_children(p.node, a);
    stack.push_back(Pending{b, {}, {}, p.dark_floor_lux, o.first_child + 1, true});
    stack.push_back(Pending{a, {}, {}, p.dark_floor_lux, o.first_child, true});
  }

  int target_samples(double area_m2) const {
    const double d = settings_.min_sample_distance_m;
    // About one sample per (2d)² of patch area, at least one, at most the cap (paper: the
    // number of additional points depends on the patch's area).
    const double wanted = std::ceil(area_m2 / (4.0 * d * d));
    return static_cast<int>(std::clamp(wanted, 1.0, double(settings_.max_samples_per_patch)));
  }

  void add_samples(const Polygon& polygon, std::int32_t node, std::vector<Sample>& samples) {
    const int target = target_samples(polygon_area(polygon));
    if (static_cast<int>(samples.size()) >= target) return;
    const double d2 = settings_.min_sample_distance_m * settings_.min_sample_distance_m;
    std::vector<Vec3> accepted;
    const auto ids = mesh_.node_vertex_ids(static_cast<std::size_t>(node));
    for (const Vec3& candidate : candidate_samples(polygon, normal_, 6 * target + 16)) {
      if (static_cast<int>(samples.size() + accepted.size()) >= target) break;
      bool far_enough = true;
      for (std::int32_t v : ids)
        if ((mesh_.vertex_position(v) - candidate).squaredNorm() < d2) far_enough = false;
      for (const Sample& s : samples)
        if (far_enough && (s.position - candidate).squaredNorm() < d2) far_enough = false;
      for (const Vec3& a : accepted)
        if (far_enough && (a - candidate).squaredNorm() < d2) far_enough = false;
      if (far_enough) accepted.push_back(candidate);
    }
    evaluate_samples(accepted, samples);
  }

  // The illuminance computed at `points`, appended to `samples`.
  void evaluate_samples(std::span<const Vec3> points, std::vector<Sample>& samples) {
    if (points.empty()) return;
    std::vector<double> values(points.size() * static_cast<std::size_t>(bands_));
    source_.evaluate(points, values);
    counters_.evaluations += points.size();
    counters_.sample_points += points.size();
    mesh_.add_sample_points(points.size());
    for (std::size_t k = 0; k < points.size(); ++k)
      samples.push_back(Sample{points[k], photometric(std::span<const double>(
                                              values.data() + k * static_cast<std::size_t>(bands_),
                                              static_cast<std::size_t>(bands_)))});
  }

  // Penumbra refinement's two points, where a bend between the spaced samples shows first:
  // the midpoint of the longest edge (the vertex a split adds), inset as vertices are, and the
  // centroid.
  void add_fine_samples(const Polygon& polygon, std::vector<Sample>& samples) {
    std::size_t longest = 0;
    double longest_m2 = -1.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const double l2 = (polygon[(i + 1) % polygon.size()] - polygon[i]).squaredNorm();
      if (l2 > longest_m2) {
        longest_m2 = l2;
        longest = i;
      }
    }
    const Vec3 centre = polygon_centroid(polygon);
    const Vec3 midpoint = 0.5 * (polygon[longest] + polygon[(longest + 1) % polygon.size()]);
    const Vec3 inward = centre - midpoint;
    const double length = inward.norm();
    const std::array<Vec3, 2> points = {
        length > 0.0
            ? Vec3(midpoint + std::min(settings_.vertex_inset_m, 0.5 * length) * inward / length)
            : midpoint,
        centre};
    evaluate_samples(points, samples);
  }

  double node_max_lux(std::int32_t node, const std::vector<Sample>& samples) const {
    double max_lux = 0.0;
    for (std::int32_t v : mesh_.node_vertex_ids(static_cast<std::size_t>(node))) {
      const auto values = mesh_.vertex_values(v);
      double lux = 0.0;
      for (int b = 0; b < bands_; ++b)
        lux += settings_.photopic_weights[static_cast<std::size_t>(b)] *
               static_cast<double>(values[static_cast<std::size_t>(b)]);
      max_lux = std::max(max_lux, std::abs(lux));
    }
    for (const Sample& s : samples) max_lux = std::max(max_lux, std::abs(s.lux));
    return max_lux;
  }

  // Whether every band at the node's vertices has the sign of the photometric field.
  bool bands_share_sign(std::int32_t node, bool positive) const {
    for (std::int32_t v : mesh_.node_vertex_ids(static_cast<std::size_t>(node)))
      for (float value : mesh_.vertex_values(v))
        if (positive ? value < 0.0f : value > 0.0f) return false;
    return true;
  }

  // The linearity test of §2.2: |E_C − E_I| ≤ ε · E_C at every sample (|E_C|, and the
  // absolute floor, for a signed change). On success the samples also give the leaf's flux
  // correction (Σ E_C / Σ E_I).
  bool is_linear(std::int32_t node, const std::vector<Sample>& samples, double floor_lux) {
    std::vector<double> interpolated(static_cast<std::size_t>(bands_));
    double sum_computed = 0.0, sum_interpolated = 0.0;
    bool own_scale = true;  // every sample was tested against its own value, not a floor
    for (const Sample& s : samples) {
      mesh_.interpolate(static_cast<std::size_t>(node), s.position, interpolated);
      const double ei = photometric(interpolated);
      const double floor = std::max(floor_lux, settings_.absolute_floor_lux);
      const double scale = std::max(std::abs(s.lux), floor);
      if (std::abs(s.lux - ei) > settings_.relative_error * scale) return false;
      own_scale = own_scale && std::abs(s.lux) >= floor;
      sum_computed += s.lux;
      sum_interpolated += ei;
    }
    // The ratio corrects the curvature of a field of one sign (a change's mesh may be negative
    // throughout). In several bands it is photometric, so it is taken only where every band
    // has the sum's sign and every sample was tested against its own value: where a floor
    // loosened the test (a delta shot's ΔIM, small against IM) a spectrum change stayed 2–3%
    // off scratch in each band. In one band it is kept there too: without it the
    // daylit office's changes came out 0.10–0.27% RMS from scratch, not 0.05–0.18% (measured).
    if ((own_scale || bands_ == 1) && sum_interpolated != 0.0 &&
        sum_computed / sum_interpolated > 0.0 && bands_share_sign(node, sum_computed > 0.0))
      mesh_.set_flux_correction(node, std::clamp(sum_computed / sum_interpolated, 0.5, 2.0));
    return true;
  }

  void process_subtree(Pending top) {
    std::vector<Pending> stack;
    stack.push_back(std::move(top));
    while (!stack.empty()) {
      Pending p = std::move(stack.back());
      stack.pop_back();
      if (p.kept) {
        copy_kept(p, stack);
        continue;
      }
      const double longest = longest_edge_length(p.polygon);
      const bool below_max_depth =
          mesh_.node(static_cast<std::size_t>(p.node)).depth < settings_.max_depth;
      const bool coarse = below_max_depth && longest >= settings_.min_sample_distance_m;
      const bool fine =
          below_max_depth && !coarse &&
          longest >= std::ldexp(settings_.min_sample_distance_m, -settings_.fine_levels);
      const bool splittable = coarse || fine;
      if (coarse) add_samples(p.polygon, p.node, p.samples);
      if (splittable && settings_.fine_levels > 0) add_fine_samples(p.polygon, p.samples);
      mesh_.set_samples(p.node, static_cast<int>(p.samples.size()));
      if (p.dark_floor_lux < 0.0)
        p.dark_floor_lux = settings_.dark_fraction * node_max_lux(p.node, p.samples);
      if (!splittable || p.samples.empty() || is_linear(p.node, p.samples, p.dark_floor_lux))
        continue;

      const PolygonSplit halves = split_across_longest_edge(p.polygon, normal_);
      // A rebuild: the old node's children have these polygons (the split depends on the
      // geometry only); those the predicate accepts are copied, not evaluated.
      const std::int32_t old_first =
          p.old_node >= 0 ? old_->node(static_cast<std::size_t>(p.old_node)).first_child : -1;
      const bool keep_a = keeps(old_first, halves.first);
      const bool keep_b = old_first >= 0 && keeps(old_first + 1, halves.second);
      const auto ids_a = keep_a ? copy_vertices(old_first) : vertices_for(halves.first);
      const auto ids_b = keep_b ? copy_vertices(old_first + 1) : vertices_for(halves.second);
      const int depth = mesh_.node(static_cast<std::size_t>(p.node)).depth + 1;
      const int root = mesh_.node(static_cast<std::size_t>(p.node)).root;
      const std::int32_t a = mesh_.add_node(ids_a, depth, root);
      const std::int32_t b = mesh_.add_node(ids_b, depth, root);
      mesh_.set_children(p.node, a);

      Pending child_a{a, halves.first, {}, p.dark_floor_lux, old_first, keep_a};
      Pending child_b{
          b, halves.second, {}, p.dark_floor_lux, old_first >= 0 ? old_first + 1 : -1, keep_b};
      const double tolerance = 1e-9 * longest;
      for (const Sample& s : p.samples) {
        if (contains_point(halves.first, normal_, s.position, tolerance))
          child_a.samples.push_back(s);
        else
          child_b.samples.push_back(s);
      }
      // Depth first, first child on top: the node order depends on the geometry only.
      stack.push_back(std::move(child_b));
      stack.push_back(std::move(child_a));
    }
  }

  Vec3 normal_;
  PointIlluminance& source_;
  const RefinementSettings& settings_;
  MeshBuildCounters& counters_;
  int bands_;
  InteractionMesh mesh_;
  std::unordered_map<VertexKey, std::int32_t, VertexKeyHash> cache_;
  const InteractionMesh* old_ = nullptr;
  const std::function<bool(const Polygon&)>* unchanged_ = nullptr;
};

}  // namespace

std::vector<Vec3> candidate_samples(const Polygon& polygon, const Vec3& normal, int attempts) {
  std::vector<Vec3> out;
  if (polygon.size() < 3) return out;
  Vec3 e1 = (polygon[1] - polygon[0]).normalized();
  const Vec3 e2 = normal.cross(e1);
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const Vec3& p : polygon) {
    const Vec3 d = p - polygon[0];
    u0 = std::min(u0, d.dot(e1));
    u1 = std::max(u1, d.dot(e1));
    v0 = std::min(v0, d.dot(e2));
    v1 = std::max(v1, d.dot(e2));
  }
  const double tolerance = -1e-9 * polygon_diameter(polygon);  // strictly inside
  for (int k = 1; k <= attempts; ++k) {
    const double u = u0 + radical_inverse(static_cast<unsigned>(k), 2) * (u1 - u0);
    const double v = v0 + radical_inverse(static_cast<unsigned>(k), 3) * (v1 - v0);
    const Vec3 p = polygon[0] + u * e1 + v * e2;
    if (contains_point(polygon, normal, p, tolerance)) out.push_back(p);
  }
  return out;
}

InteractionMesh build_interaction_mesh(const std::vector<Polygon>& pieces, const Vec3& normal,
                                       PointIlluminance& source, const RefinementSettings& settings,
                                       MeshBuildCounters& counters) {
  Builder builder(normal, source, settings, counters);
  return builder.run(pieces);
}

InteractionMesh rebuild_interaction_mesh(const InteractionMesh& old,
                                         const std::vector<Polygon>& pieces, const Vec3& normal,
                                         PointIlluminance& source,
                                         const RefinementSettings& settings,
                                         MeshBuildCounters& counters,
                                         const std::function<bool(const Polygon&)>& unchanged) {
  Builder builder(normal, source, settings, counters);
  builder.rebuild_from(old, unchanged);
  return builder.run(pieces);
}

}  // namespace imrad
