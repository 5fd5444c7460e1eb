#pragma once
// The one subdivision rule of imrad: a convex polygon is cut by the line through the midpoint
// of its longest edge and its vertex centroid. For a triangle this is longest-edge bisection,
// for a parallelogram it halves the long side. Being a function of the polygon alone, two
// meshes of one surface split identically, so the union of trees is the union of node sets.
#include <optional>
#include <utility>

#include "solver/geometry/polygon.hpp"

namespace imrad {

struct PolygonSplit {
  Polygon first, second;  // first: the side the cut line's normal (n × (centroid − mid)) faces
};

// `normal` is the polygon's unit normal. Children keep the parent's orientation.
PolygonSplit split_across_longest_edge(const Polygon& polygon, const Vec3& normal);

// The polygon cut along the line through `line_point` whose in-plane unit normal is
// `cut_normal` (first: the side it faces); a discontinuity split. None when the line leaves
// less than `min_width_m` of the polygon on a side.
std::optional<PolygonSplit> split_along_line(const Polygon& polygon, const Vec3& line_point,
                                             const Vec3& cut_normal, double min_width_m);

double longest_edge_length(const Polygon& polygon);

// Signed area of triangle (a, b, c) seen along `normal`.
inline double signed_area(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal) {
  return 0.5 * (b - a).cross(c - a).dot(normal);
}

// Point in a convex polygon (on the boundary counts, within tolerance_m).
bool contains_point(const Polygon& convex, const Vec3& normal, const Vec3& point,
                    double tolerance_m);

}  // namespace imrad
