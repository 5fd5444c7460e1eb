#include "solver/mesh/tree_overlay.hpp"

#include <algorithm>
#include <cmath>

#include "solver/geometry/polygon_split.hpp"

namespace imrad {
namespace {

// The same corners in the same order, to a billionth of the polygon's size (two trees may
// keep a shared corner from different neighbours' arithmetic).
bool same_polygon(const Polygon& a, const Polygon& b) {
  if (a.size() != b.size()) return false;
  const double tolerance2 = 1e-18 * (a.empty() ? 0.0 : (a[0] - a[a.size() / 2]).squaredNorm());
  for (std::size_t i = 0; i < a.size(); ++i)
    if ((a[i] - b[i]).squaredNorm() > tolerance2) return false;
  return true;
}

// `mesh` null: no tree here (a layer that sent nothing to this surface).
bool has_children(const InteractionMesh* mesh, std::int64_t node) {
  return mesh != nullptr && node >= 0 &&
         mesh->node(static_cast<std::size_t>(node)).first_child >= 0;
}

// The line a node's children were cut along: a point on it and the unit normal facing the
// first child.
struct CutLine {
  Vec3 point;
  Vec3 normal;
};

std::optional<CutLine> cut_line(const InteractionMesh& mesh, std::size_t node,
                                const Vec3& plane_normal) {
  const auto first = static_cast<std::size_t>(mesh.node(node).first_child);
  const Polygon a = mesh.node_polygon(first), b = mesh.node_polygon(first + 1);
  std::vector<Vec3> shared;
  for (const Vec3& p : a)
    if (std::find(b.begin(), b.end(), p) != b.end() &&
        std::find(shared.begin(), shared.end(), p) == shared.end())
      shared.push_back(p);
  if (shared.size() < 2) return std::nullopt;
  Vec3 across = plane_normal.cross(shared[1] - shared[0]);
  if (across.norm() == 0.0) return std::nullopt;
  across.normalize();
  if (across.dot(polygon_centroid(a) - shared[0]) < 0.0) across = -across;
  return CutLine{shared[0], across};
}

enum class Side { first, second, both };

Side side_of(const Polygon& polygon, const CutLine& line, double tolerance_m) {
  bool above = false, below = false;
  for (const Vec3& v : polygon) {
    const double d = line.normal.dot(v - line.point);
    above = above || d > tolerance_m;
    below = below || d < -tolerance_m;
  }
  if (above && below) return Side::both;
  return below ? Side::second : Side::first;
}

// Overlay children where exact covers split: the first such tree's children; the trees that
// split the same way follow exactly, the others cover the children with their node.
// A split by the longest-edge rule is redone on the overlay's polygon, as the trees did.
OverlayChildren follow_exact_split(const Polygon& polygon, const Vec3& normal,
                                   const std::vector<const InteractionMesh*>& meshes,
                                   const std::vector<OverlayCover>& covers, std::size_t by) {
  const InteractionMesh& m = *meshes[by];
  const auto first =
      static_cast<std::size_t>(m.node(static_cast<std::size_t>(covers[by].node)).first_child);
  OverlayChildren out{{m.node_polygon(first), m.node_polygon(first + 1)}, {covers, covers}};
  PolygonSplit halves = split_across_longest_edge(polygon, normal);
  if (same_polygon(halves.first, out.polygons[0]) && same_polygon(halves.second, out.polygons[1]))
    out.polygons = {std::move(halves.first), std::move(halves.second)};
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const OverlayCover& c = covers[k];
    if (c.node < 0) continue;
    const bool splits = c.exact && has_children(meshes[k], c.node);
    const auto kf = splits ? static_cast<std::size_t>(
                                 meshes[k]->node(static_cast<std::size_t>(c.node)).first_child)
                           : 0;
    const bool alike =
        splits && (k == by || (same_polygon(meshes[k]->node_polygon(kf), out.polygons[0]) &&
                               same_polygon(meshes[k]->node_polygon(kf + 1), out.polygons[1])));
    for (std::size_t side = 0; side < 2; ++side)
      out.covers[side][k] = alike ? OverlayCover{static_cast<std::int64_t>(kf + side), true}
                                  : OverlayCover{c.node, false};
  }
  return out;
}

}  // namespace

std::optional<OverlayChildren> overlay_split(const Polygon& polygon, const Vec3& normal,
                                             const std::vector<const InteractionMesh*>& meshes,
                                             std::vector<OverlayCover>& covers) {
  for (std::size_t k = 0; k < meshes.size(); ++k)
    if (covers[k].exact && has_children(meshes[k], covers[k].node))
      return follow_exact_split(polygon, normal, meshes, covers, k);
  const double tolerance = 1e-9 * polygon_diameter(polygon);
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    // A coarser node of tree k contains the polygon: find which of its children do.
    while (has_children(meshes[k], covers[k].node)) {
      const InteractionMesh& m = *meshes[k];
      const auto node = static_cast<std::size_t>(covers[k].node);
      const auto first = static_cast<std::size_t>(m.node(node).first_child);
      const std::optional<CutLine> line = cut_line(m, node, normal);
      if (!line) break;  // children that share no cut (not made by a split): kept coarse
      const Side side = side_of(polygon, *line, tolerance);
      if (side == Side::both) {
        const std::optional<PolygonSplit> halves =
            split_along_line(polygon, line->point, line->normal, tolerance);
        if (!halves) break;
        OverlayChildren out{{halves->first, halves->second}, {covers, covers}};
        out.covers[0][k] = OverlayCover{static_cast<std::int64_t>(first), false};
        out.covers[1][k] = OverlayCover{static_cast<std::int64_t>(first + 1), false};
        return out;
      }
      const std::size_t child = first + (side == Side::second ? 1 : 0);
      covers[k] = OverlayCover{static_cast<std::int64_t>(child),
                               same_polygon(m.node_polygon(child), polygon)};
      if (covers[k].exact) return overlay_split(polygon, normal, meshes, covers);
    }
  }
  return std::nullopt;
}

}  // namespace imrad
