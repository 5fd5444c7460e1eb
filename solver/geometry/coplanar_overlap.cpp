#include "solver/geometry/coplanar_overlap.hpp"

#include <algorithm>
#include <cmath>

namespace imrad {
namespace {

// Normals this close (cosine) count as one direction: CAD faces doubled by an export agree to
// rounding, and a rug drawn on the floor exactly.
constexpr double kSameNormalCosine = 1.0 - 1e-6;
constexpr double kOverlapFraction = 1e-6;

struct Bounds {
  Vec3 lo, hi;
};

Bounds bounds_of(const PlanarFace& face, double margin) {
  Bounds b{Vec3::Constant(1e300), Vec3::Constant(-1e300)};
  for (const Polygon& p : face.pieces)
    for (const Vec3& v : p) {
      b.lo = b.lo.cwiseMin(v);
      b.hi = b.hi.cwiseMax(v);
    }
  b.lo -= Vec3::Constant(margin);
  b.hi += Vec3::Constant(margin);
  return b;
}

bool boxes_meet(const Bounds& a, const Bounds& b) {
  return (a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all();
}

bool same_plane(const PlanarFace& a, const PlanarFace& b, double tolerance_m) {
  if (a.pieces.empty() || b.pieces.empty() || a.pieces.front().empty()) return false;
  if (a.normal.dot(b.normal) < kSameNormalCosine) return false;
  const Vec3& on_b = b.pieces.front().front();
  for (const Polygon& p : a.pieces)
    for (const Vec3& v : p)
      if (std::abs(b.normal.dot(v - on_b)) > tolerance_m) return false;
  return true;
}

// Sutherland–Hodgman: `subject` clipped to the inner side of the line a→b (inside: to the
// left of a→b about `normal`).
Polygon clip_by_edge(const Polygon& subject, const Vec3& a, const Vec3& b, const Vec3& normal) {
  const Vec3 inward = normal.cross(b - a);
  const auto side = [&](const Vec3& p) { return inward.dot(p - a); };
  Polygon out;
  for (std::size_t i = 0; i < subject.size(); ++i) {
    const Vec3& p = subject[i];
    const Vec3& q = subject[(i + 1) % subject.size()];
    const double sp = side(p), sq = side(q);
    if (sp >= 0.0) out.push_back(p);
    if ((sp >= 0.0) != (sq >= 0.0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
  }
  return out;
}

}  // namespace

double convex_overlap_area(const Polygon& a, const Polygon& b, const Vec3& normal) {
  if (a.size() < 3 || b.size() < 3) return 0.0;
  Polygon clipped;
  clipped.reserve(a.size());
  for (const Vec3& v : a) clipped.push_back(v - normal * normal.dot(v - b.front()));
  for (std::size_t i = 0; i < b.size() && clipped.size() >= 3; ++i)
    clipped = clip_by_edge(clipped, b[i], b[(i + 1) % b.size()], normal);
  return clipped.size() >= 3 ? polygon_area(clipped) : 0.0;
}

bool inside_convex(const Polygon& piece, const Vec3& normal, const Vec3& point,
                   double tolerance_m) {
  if (piece.size() < 3 || std::abs(normal.dot(point - piece.front())) > tolerance_m) return false;
  for (std::size_t i = 0; i < piece.size(); ++i) {
    const Vec3& a = piece[i];
    const Vec3& b = piece[(i + 1) % piece.size()];
    if (normal.cross(b - a).dot(point - a) < 0.0) return false;
  }
  return true;
}

std::vector<CoveredFace> find_covered_faces(std::span<const PlanarFace> faces,
                                            double plane_tolerance_m) {
  std::vector<Bounds> box(faces.size());
  std::vector<std::size_t> order(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    box[i] = bounds_of(faces[i], plane_tolerance_m);
    order[i] = i;
  }
  // Sweep along x: a face meets only those whose x-interval starts before its own ends.
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return box[a].lo.x() < box[b].lo.x(); });
  std::vector<CoveredFace> found;
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const std::size_t i = order[oi];
    for (std::size_t oj = oi + 1; oj < order.size() && box[order[oj]].lo.x() <= box[i].hi.x();
         ++oj) {
      const std::size_t j = order[oj];
      if (!boxes_meet(box[i], box[j]) || !same_plane(faces[i], faces[j], plane_tolerance_m))
        continue;
      double overlap = 0.0;
      for (const Polygon& a : faces[i].pieces)
        for (const Polygon& b : faces[j].pieces)
          overlap += convex_overlap_area(a, b, faces[j].normal);
      const double smaller = std::min(faces[i].area_m2, faces[j].area_m2);
      if (overlap <= kOverlapFraction * smaller) continue;
      const PlanarFace* covering = &faces[i];
      const PlanarFace* covered = &faces[j];
      const double larger = std::max(faces[i].area_m2, faces[j].area_m2);
      const bool same_size = larger - smaller <= 1e-9 * larger;
      if (same_size ? faces[j].id > faces[i].id : faces[j].area_m2 < faces[i].area_m2)
        std::swap(covering, covered);
      found.push_back({covered->id, covering->id, overlap});
    }
  }
  std::sort(found.begin(), found.end(), [](const CoveredFace& a, const CoveredFace& b) {
    return a.covered != b.covered ? a.covered < b.covered : a.covering < b.covering;
  });
  return found;
}

}  // namespace imrad
