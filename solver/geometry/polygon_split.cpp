#include "solver/geometry/polygon_split.hpp"

#include <algorithm>
#include <cmath>

namespace imrad {
namespace {

// Both halves come from the same clip arithmetic (negating a plane is exact), so the points
// the siblings share are bit-identical.
PolygonSplit clip_both_sides(const Polygon& polygon, const Vec3& point, const Vec3& cut_normal) {
  PolygonSplit split;
  split.first = clip_by_plane(polygon, point, cut_normal);
  split.second = clip_by_plane(polygon, point, -cut_normal);
  for (Polygon* p : {&split.first, &split.second}) {
    Polygon cleaned;
    for (const Vec3& v : *p)
      if (cleaned.empty() || (cleaned.back() - v).squaredNorm() > 1e-24) cleaned.push_back(v);
    while (cleaned.size() > 1 && (cleaned.front() - cleaned.back()).squaredNorm() <= 1e-24)
      cleaned.pop_back();
    *p = std::move(cleaned);
  }
  return split;
}

}  // namespace

double longest_edge_length(const Polygon& polygon) {
  double longest = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    longest = std::max(longest, (polygon[(i + 1) % polygon.size()] - polygon[i]).squaredNorm());
  return std::sqrt(longest);
}

PolygonSplit split_across_longest_edge(const Polygon& polygon, const Vec3& normal) {
  const std::size_t count = polygon.size();
  std::size_t longest = 0;
  double longest_length2 = -1.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double l2 = (polygon[(i + 1) % count] - polygon[i]).squaredNorm();
    // Ties go to the lowest index so the rule is a pure function of the vertex list.
    if (l2 > longest_length2 * (1.0 + 1e-12)) {
      longest_length2 = l2;
      longest = i;
    }
  }
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& v : polygon) centroid += v;
  centroid /= static_cast<double>(count);

  const Vec3 mid = 0.5 * (polygon[longest] + polygon[(longest + 1) % count]);
  const Vec3 along = centroid - mid;
  Vec3 cut_normal = normal.cross(along);  // the cut line's normal, in the polygon's plane
  cut_normal.normalize();
  return clip_both_sides(polygon, mid, cut_normal);
}

std::optional<PolygonSplit> split_along_line(const Polygon& polygon, const Vec3& line_point,
                                             const Vec3& cut_normal, double min_width_m) {
  double below = 0.0, above = 0.0;
  for (const Vec3& v : polygon) {
    const double d = cut_normal.dot(v - line_point);
    below = std::min(below, d);
    above = std::max(above, d);
  }
  if (above < min_width_m || -below < min_width_m) return std::nullopt;
  PolygonSplit split = clip_both_sides(polygon, line_point, cut_normal);
  if (split.first.size() < 3 || split.second.size() < 3) return std::nullopt;
  return split;
}

bool contains_point(const Polygon& convex, const Vec3& normal, const Vec3& point,
                    double tolerance_m) {
  const std::size_t count = convex.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3& a = convex[i];
    const Vec3& b = convex[(i + 1) % count];
    const Vec3 edge = b - a;
    const double length = edge.norm();
    if (length == 0.0) continue;
    // Distance of the point to the edge's line, positive inside (left of the edge about n).
    const double inside = normal.cross(edge).dot(point - a) / length;
    if (inside < -tolerance_m) return false;
  }
  return true;
}

}  // namespace imrad
