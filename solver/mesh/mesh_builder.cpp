#include "solver/mesh/mesh_builder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <unordered_map>

#include "solver/geometry/polygon_split.hpp"
#include "solver/mesh/discontinuity_split.hpp"
#include "solver/mesh/patch_criterion.hpp"
#include "solver/mesh/region_vertex_cache.hpp"

namespace imrad {
namespace {

// The side of a value-jump line a patch lies on: corners on the line's segment are evaluated
// a little further inside, off the line, so that a shadow ray settles which side it is.
struct JumpSide {
  Vec3 a, b;    // the line's segment (beyond it the light is continuous across the cut)
  Vec3 inward;  // unit, in the plane, into the patch
  bool touches(const Vec3& corner, double tolerance_m) const {
    const Vec3 d = b - a;
    const double t = d.dot(corner - a) / d.squaredNorm();
    return std::abs(inward.dot(corner - a)) <= tolerance_m && t >= -1e-9 && t <= 1.0 + 1e-9;
  }
};

struct Pending {
  std::int32_t node = -1;
  Polygon polygon;
  std::vector<PatchSample> samples;  // inherited from the parent, reused (paper §2.2)
  double dark_floor_lux = -1.0;
  std::int32_t old_node = -1;  // a rebuild: the node of the old mesh with this polygon
  bool kept = false;           // a rebuild: the old node's subtree is copied as it is
  std::uint32_t region = RegionVertexCache::kWhole;
  std::vector<std::uint32_t> lines;  // discontinuity lines that may cross the patch
  std::vector<JumpSide> jumps;
};

// At most this many lines are probed on one patch (the longest chords).
constexpr std::size_t kMaxProbedLines = 8;
// Corners on a value-jump line are evaluated this many vertex insets off it.
constexpr double kJumpInsets = 10.0;
// A line closer than this fraction of min_sample_distance to a side leaves no patch there.
constexpr double kMinLinePieceFraction = 1e-3;

class Builder : private PatchCriterion {
 public:
  Builder(const Vec3& normal, PointIlluminance& source, const RefinementSettings& settings,
          MeshBuildCounters& counters, const DiscontinuityLines* lines)
      : PatchCriterion(normal, source, settings, counters),
        lines_(lines != nullptr && !lines->empty() ? lines : nullptr) {}

  // A rebuild keeps the subtrees of `old` whose polygons `unchanged` accepts.
  void rebuild_from(const InteractionMesh& old,
                    const std::function<bool(const Polygon&)>& unchanged) {
    old_ = &old;
    unchanged_ = &unchanged;
  }

  InteractionMesh run(const std::vector<Polygon>& pieces) {
    std::vector<Pending> roots;
    std::vector<std::uint32_t> all_lines;
    if (lines_)
      for (std::size_t k = 0; k < lines_->size(); ++k)
        all_lines.push_back(static_cast<std::uint32_t>(k));
    for (std::size_t r = 0; r < pieces.size(); ++r) {
      const std::int32_t old_root =
          old_ && r < old_->root_count() ? static_cast<std::int32_t>(r) : -1;
      const bool keep = keeps(old_root, pieces[r]);
      const auto ids = keep ? copy_vertices(old_root, RegionVertexCache::kWhole)
                            : vertices_for(pieces[r], RegionVertexCache::kWhole, {});
      mesh_.add_node(ids, 0, static_cast<int>(r));
      Pending root;
      root.node = static_cast<std::int32_t>(r);
      root.polygon = pieces[r];
      root.dark_floor_lux = -1.0;
      root.old_node = old_root;
      root.kept = keep;
      root.lines = all_lines;
      roots.push_back(std::move(root));
    }
    mesh_.set_root_count(pieces.size());
    for (Pending& root : roots) process_subtree(std::move(root));
    counters_.nodes += mesh_.nodes().size();
    return std::move(mesh_);
  }

 private:
  // Where a corner's illuminance is evaluated: a little inside its patch, and off any
  // value-jump line it lies on, on the patch's side.
  Vec3 evaluation_point(const Vec3& corner, const Vec3& centre,
                        std::span<const JumpSide> jumps) const {
    const Vec3 inward = centre - corner;
    const double length = inward.norm();
    Vec3 p = length > 0.0
                 ? Vec3(corner + std::min(settings_.vertex_inset_m, 0.5 * length) * inward / length)
                 : corner;
    for (const JumpSide& j : jumps)
      if (j.touches(corner, 1e-9 * (1.0 + length)))
        p += std::min(kJumpInsets * settings_.vertex_inset_m, 0.25 * length) * j.inward;
    return p;
  }

  // Vertex ids of a polygon, computing the illuminance of vertices not seen before.
  std::vector<std::int32_t> vertices_for(const Polygon& polygon, std::uint32_t region,
                                         std::span<const JumpSide> jumps) {
    std::vector<std::int32_t> ids(polygon.size(), -1);
    std::vector<Vec3> fresh;
    std::vector<std::size_t> fresh_index;
    Vec3 centre = Vec3::Zero();
    for (const Vec3& v : polygon) centre += v;
    centre /= static_cast<double>(polygon.size());
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      ids[i] = cache_.find(polygon[i], region);
      if (ids[i] < 0) {
        fresh.push_back(polygon[i]);
        fresh_index.push_back(i);
      }
    }
    if (fresh.empty()) return ids;
    std::vector<Vec3> inset(fresh.size());
    for (std::size_t k = 0; k < fresh.size(); ++k)
      inset[k] = evaluation_point(fresh[k], centre, jumps);
    std::vector<double> values(fresh.size() * static_cast<std::size_t>(bands_));
    source_.evaluate(inset, values);
    counters_.evaluations += fresh.size();
    for (std::size_t k = 0; k < fresh.size(); ++k) {
      const std::int32_t id = mesh_.add_vertex(
          fresh[k], std::span<const double>(values.data() + k * static_cast<std::size_t>(bands_),
                                            static_cast<std::size_t>(bands_)));
      cache_.add(fresh[k], region, id);
      ids[fresh_index[k]] = id;
    }
    return ids;
  }

  // Whether the old node (-1: none) has this very polygon and is kept with its subtree.
  bool keeps(std::int32_t old_node, const Polygon& polygon) const {
    if (old_node < 0) return false;
    const auto ids = old_->node_vertex_ids(static_cast<std::size_t>(old_node));
    if (ids.size() != polygon.size()) return false;
    for (std::size_t v = 0; v < ids.size(); ++v)
      if (old_->vertex_position(ids[v]) != polygon[v]) return false;
    return (*unchanged_)(polygon);
  }

  // Vertex ids of an old node's polygon, with the old mesh's values.
  std::vector<std::int32_t> copy_vertices(std::int32_t old_node, std::uint32_t region) {
    std::vector<std::int32_t> ids;
    std::vector<double> values(static_cast<std::size_t>(bands_));
    for (std::int32_t v : old_->node_vertex_ids(static_cast<std::size_t>(old_node))) {
      if (const auto it = copied_.find(v); it != copied_.end()) {
        ids.push_back(it->second);
        continue;
      }
      const Vec3& position = old_->vertex_position(v);
      std::int32_t id = cache_.find(position, region);
      if (id < 0) {
        const auto old_values = old_->vertex_values(v);
        std::copy(old_values.begin(), old_values.end(), values.begin());
        id = mesh_.add_vertex(position, values);
        cache_.add(position, region, id);
      }
      copied_.emplace(v, id);
      ids.push_back(id);
    }
    return ids;
  }

  // Whether the old node's children have a corner each with values of their own (a
  // value-jump split).
  bool split_by_jump(const InteractionMesh::Node& o) const {
    const auto a = old_->node_vertex_ids(static_cast<std::size_t>(o.first_child));
    const auto b = old_->node_vertex_ids(static_cast<std::size_t>(o.first_child) + 1);
    for (std::int32_t va : a)
      for (std::int32_t vb : b)
        if (va != vb && old_->vertex_position(va) == old_->vertex_position(vb)) return true;
    return false;
  }

  // A kept node: the old node's criterion data and children, copied (depth first, as built).
  void copy_kept(const Pending& p, std::vector<Pending>& stack) {
    const InteractionMesh::Node& o = old_->node(static_cast<std::size_t>(p.old_node));
    mesh_.set_samples(p.node, o.samples);
    mesh_.set_flux_correction(p.node, static_cast<double>(o.flux_correction));
    if (o.first_child < 0) return;
    const int depth = mesh_.node(static_cast<std::size_t>(p.node)).depth + 1;
    const int root = mesh_.node(static_cast<std::size_t>(p.node)).root;
    const bool jump = split_by_jump(o);
    const std::uint32_t region_a = jump ? cache_.new_region(p.region) : p.region;
    const std::uint32_t region_b = jump ? cache_.new_region(p.region) : p.region;
    const auto ids_a = copy_vertices(o.first_child, region_a);
    const auto ids_b = copy_vertices(o.first_child + 1, region_b);
    const std::int32_t a = mesh_.add_node(ids_a, depth, root);
    const std::int32_t b = mesh_.add_node(ids_b, depth, root);
    mesh_.set_children(p.node, a);
    for (int side = 1; side >= 0; --side) {
      Pending kept;
      kept.node = side == 0 ? a : b;
      kept.dark_floor_lux = p.dark_floor_lux;
      kept.old_node = o.first_child + side;
      kept.kept = true;
      kept.region = side == 0 ? region_a : region_b;
      stack.push_back(std::move(kept));
    }
  }

  // The lines crossing the patch (its candidates narrowed to those), each probed either side
  // of its chord; the probes join the patch's samples. Returns the chord whose probes fail the
  // criterion worst, once the patch is known not to be linear (see split_line).
  std::vector<LineChord> probe_lines(Pending& p, std::vector<std::size_t>& probe_begin) {
    if (!lines_ || p.lines.empty() ||
        mesh_.node(static_cast<std::size_t>(p.node)).depth >= settings_.max_depth)
      return {};
    const double min_width = kMinLinePieceFraction * settings_.min_sample_distance_m;
    std::vector<LineChord> chords =
        crossing_chords(p.polygon, normal_, *lines_, p.lines, min_width);
    p.lines.clear();
    for (const LineChord& c : chords) p.lines.push_back(c.line);
    if (chords.size() > kMaxProbedLines) chords.resize(kMaxProbedLines);
    for (const LineChord& c : chords) {
      probe_begin.push_back(p.samples.size());
      evaluate_samples(chord_probes(c, p.polygon, normal_), p.samples);
    }
    probe_begin.push_back(p.samples.size());
    return chords;
  }

  // Of the probed chords, the one whose probes fail the criterion worst; -1 when none fails.
  int split_line(const Pending& p, const std::vector<LineChord>& chords,
                 const std::vector<std::size_t>& probe_begin) const {
    int best = -1;
    double worst = 1.0;
    for (std::size_t c = 0; c < chords.size(); ++c)
      for (std::size_t s = probe_begin[c]; s < probe_begin[c + 1]; ++s) {
        const double error = sample_error(p.node, p.samples[s], p.dark_floor_lux);
        if (error > worst) {
          worst = error;
          best = static_cast<int>(c);
        }
      }
    return best;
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
      std::vector<std::size_t> probe_begin;
      const std::vector<LineChord> chords = probe_lines(p, probe_begin);
      mesh_.set_samples(p.node, static_cast<int>(p.samples.size()));
      if (p.dark_floor_lux < 0.0)
        p.dark_floor_lux = settings_.dark_fraction * node_max_lux(p.node, p.samples);
      if ((!splittable && chords.empty()) || p.samples.empty() ||
          is_linear(p.node, p.samples, p.dark_floor_lux))
        continue;
      const int line = split_line(p, chords, probe_begin);
      std::optional<PolygonSplit> along;
      if (line >= 0) {
        const LineChord& c = chords[static_cast<std::size_t>(line)];
        along = split_along_line(p.polygon, c.a, c.cut_normal,
                                 kMinLinePieceFraction * settings_.min_sample_distance_m);
      }
      if (along) {
        split(p, *along, &chords[static_cast<std::size_t>(line)], stack);
      } else if (splittable) {
        split(p, split_across_longest_edge(p.polygon, normal_), nullptr, stack);
      }
    }
  }

  // The node's two children from `halves` (along `chord` for a discontinuity split), pushed
  // on the stack with their share of the samples.
  void split(const Pending& p, const PolygonSplit& halves, const LineChord* chord,
             std::vector<Pending>& stack) {
    const bool jump = chord != nullptr && (*lines_)[chord->line].value_jump;
    std::array<Pending, 2> child;
    for (int side = 0; side < 2; ++side) {
      Pending& c = child[static_cast<std::size_t>(side)];
      c.polygon = side == 0 ? halves.first : halves.second;
      c.dark_floor_lux = p.dark_floor_lux;
      c.region = jump ? cache_.new_region(p.region) : p.region;
      c.jumps = p.jumps;
      if (jump) {
        const DiscontinuityLine& line = (*lines_)[chord->line];
        c.jumps.push_back(
            JumpSide{line.a, line.b, side == 0 ? chord->cut_normal : Vec3(-chord->cut_normal)});
      }
      for (std::uint32_t l : p.lines)
        if (chord == nullptr || l != chord->line) c.lines.push_back(l);
    }
    // A rebuild: the old node's children, where they have these polygons, are copied when
    // the predicate accepts them, not evaluated.
    const std::int32_t old_first =
        p.old_node >= 0 ? old_->node(static_cast<std::size_t>(p.old_node)).first_child : -1;
    std::array<std::vector<std::int32_t>, 2> ids;
    for (int side = 0; side < 2; ++side) {
      Pending& c = child[static_cast<std::size_t>(side)];
      c.old_node = old_first >= 0 ? old_first + side : -1;
      c.kept = keeps(c.old_node, c.polygon);
      ids[static_cast<std::size_t>(side)] =
          c.kept ? copy_vertices(c.old_node, c.region) : vertices_for(c.polygon, c.region, c.jumps);
    }
    const int depth = mesh_.node(static_cast<std::size_t>(p.node)).depth + 1;
    const int root = mesh_.node(static_cast<std::size_t>(p.node)).root;
    child[0].node = mesh_.add_node(ids[0], depth, root);
    child[1].node = mesh_.add_node(ids[1], depth, root);
    mesh_.set_children(p.node, child[0].node);
    const double tolerance = 1e-9 * longest_edge_length(p.polygon);
    for (const PatchSample& s : p.samples) {
      if (contains_point(child[0].polygon, normal_, s.position, tolerance))
        child[0].samples.push_back(s);
      else
        child[1].samples.push_back(s);
    }
    // Depth first, first child on top: the node order depends on the geometry only.
    stack.push_back(std::move(child[1]));
    stack.push_back(std::move(child[0]));
  }

  const DiscontinuityLines* lines_ = nullptr;
  RegionVertexCache cache_;
  std::unordered_map<std::int32_t, std::int32_t> copied_;  // a rebuild: old vertex → new
  const InteractionMesh* old_ = nullptr;
  const std::function<bool(const Polygon&)>* unchanged_ = nullptr;
};

}  // namespace

InteractionMesh build_interaction_mesh(const std::vector<Polygon>& pieces, const Vec3& normal,
                                       PointIlluminance& source, const RefinementSettings& settings,
                                       MeshBuildCounters& counters,
                                       const DiscontinuityLines* lines) {
  Builder builder(normal, source, settings, counters, lines);
  return builder.run(pieces);
}

InteractionMesh rebuild_interaction_mesh(
    const InteractionMesh& old, const std::vector<Polygon>& pieces, const Vec3& normal,
    PointIlluminance& source, const RefinementSettings& settings, MeshBuildCounters& counters,
    const std::function<bool(const Polygon&)>& unchanged, const DiscontinuityLines* lines) {
  Builder builder(normal, source, settings, counters, lines);
  builder.rebuild_from(old, unchanged);
  return builder.run(pieces);
}

}  // namespace imrad
