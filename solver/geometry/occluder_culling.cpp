#include "solver/geometry/occluder_culling.hpp"

#include <algorithm>
#include <numeric>

namespace imrad {

OccluderCulling::OccluderCulling(const std::vector<Polygon>& blockers, double tolerance_m,
                                 std::size_t max_occluders)
    : tolerance_m_(tolerance_m) {
  std::vector<std::size_t> order(blockers.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> areas(blockers.size());
  for (std::size_t i = 0; i < blockers.size(); ++i)
    areas[i] = blockers[i].size() >= 3 ? polygon_area(blockers[i]) : 0.0;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return areas[x] > areas[y]; });
  for (std::size_t k = 0; k < order.size() && occluders_.size() < max_occluders; ++k) {
    const Polygon& p = blockers[order[k]];
    if (areas[order[k]] <= 0.0) break;
    Occluder o;
    const Vec3 centroid = polygon_centroid(p);
    o.normal = polygon_normal(p);
    o.offset = o.normal.dot(centroid);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& v0 = p[i];
      const Vec3& v1 = p[(i + 1) % p.size()];
      Vec3 out = (v1 - v0).cross(o.normal);
      if (out.norm() <= 0.0) continue;
      out.normalize();
      if (out.dot(centroid - v0) > 0.0) out = -out;  // either winding
      o.edge_normals.push_back(out);
      o.edge_offsets.push_back(out.dot(v0));
    }
    occluders_.push_back(std::move(o));
  }
}

// With a on the + side of the occluder's plane and b on the − side, the crossing point of the
// segment s–r is a central projection of s from r (and of r from s), which maps convex hulls
// to convex hulls: the crossings of all segments lie in the hull of the vertex-pair crossings,
// so these inside the (convex) occluder mean all are.
bool OccluderCulling::blocks(const Occluder& o, const Polygon& a, const Polygon& b) const {
  const double tol = tolerance_m_;
  double a_min = 1e300, a_max = -1e300, b_min = 1e300, b_max = -1e300;
  for (const Vec3& v : a) {
    const double d = o.normal.dot(v) - o.offset;
    a_min = std::min(a_min, d);
    a_max = std::max(a_max, d);
  }
  for (const Vec3& v : b) {
    const double d = o.normal.dot(v) - o.offset;
    b_min = std::min(b_min, d);
    b_max = std::max(b_max, d);
  }
  double sign = 1.0;
  if (a_min >= -tol && b_max <= tol) {
    sign = 1.0;
  } else if (a_max <= tol && b_min >= -tol) {
    sign = -1.0;
  } else {
    return false;
  }
  // Every vertex pair must cross the plane, not run along it; and neither polygon may lie in
  // the plane (the receiver itself, or a coplanar neighbour: segments end there, they do not
  // cross it).
  const double gap = sign > 0.0 ? a_min - b_max : b_min - a_max;
  const double a_off = sign > 0.0 ? a_max : -a_min;
  const double b_off = sign > 0.0 ? -b_min : b_max;
  if (gap < 10.0 * tol || a_off < 10.0 * tol || b_off < 10.0 * tol) return false;
  for (const Vec3& s : a) {
    const double ds = sign * (o.normal.dot(s) - o.offset);
    for (const Vec3& r : b) {
      const double dr = sign * (o.normal.dot(r) - o.offset);
      const Vec3 x = s + (r - s) * (ds / (ds - dr));
      for (std::size_t e = 0; e < o.edge_normals.size(); ++e)
        if (o.edge_normals[e].dot(x) - o.edge_offsets[e] > tol) return false;
    }
  }
  return true;
}

bool OccluderCulling::separates(const Polygon& a, const Polygon& b) const {
  if (a.empty() || b.empty()) return false;
  for (const Occluder& o : occluders_)
    if (blocks(o, a, b)) return true;
  return false;
}

bool OccluderCulling::separates_all(const std::vector<Polygon>& a,
                                    const std::vector<Polygon>& b) const {
  if (a.empty() || b.empty() || occluders_.empty()) return false;
  for (const Polygon& pa : a)
    for (const Polygon& pb : b)
      if (!separates(pa, pb)) return false;
  return true;
}

}  // namespace imrad
