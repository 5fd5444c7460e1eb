#include "solver/geometry/shaft.hpp"

#include <algorithm>
#include <limits>

namespace imrad {
namespace {

// Whether some t in [t0, t1] has, on every axis k, lo0 + lo1 t ≤ obstacle.max and
// hi0 + hi1 t ≥ obstacle.min: the moving box (lo(t), hi(t)) overlaps the obstacle.
bool moving_box_meets(const Vec3& lo0, const Vec3& lo1, const Vec3& hi0, const Vec3& hi1,
                      const Box3& obstacle, double t0, double t1) {
  // c + d t ≤ bound over [t0, t1], narrowed.
  const auto at_most = [&](double c, double d, double bound) {
    if (d > 0.0)
      t1 = std::min(t1, (bound - c) / d);
    else if (d < 0.0)
      t0 = std::max(t0, (bound - c) / d);
    else if (c > bound)
      t1 = -std::numeric_limits<double>::infinity();
  };
  for (int k = 0; k < 3; ++k) {
    at_most(lo0[k], lo1[k], obstacle.max()[k]);
    at_most(-hi0[k], -hi1[k], -obstacle.min()[k]);
  }
  return t0 <= t1;
}

double surface_area(const Box3& b) {
  const Vec3 e = b.sizes();
  return 2.0 * (e.x() * e.y() + e.y() * e.z() + e.z() * e.x());
}

}  // namespace

bool segments_between_meet(const Box3& a, const Box3& b, const Box3& obstacle) {
  if (a.isEmpty() || b.isEmpty() || obstacle.isEmpty()) return false;
  // (1 − t) A + t B: lo = A.min + t (B.min − A.min), hi likewise.
  return moving_box_meets(a.min(), b.min() - a.min(), a.max(), b.max() - a.max(), obstacle, 0.0,
                          1.0);
}

bool rays_through_meet(const Box3& from, const Box3& through, const Box3& obstacle) {
  if (segments_between_meet(from, through, obstacle)) return true;
  if (from.isEmpty() || through.isEmpty() || obstacle.isEmpty()) return false;
  // Beyond `through`, t ≥ 1: (1 − t) ≤ 0 flips A's bounds, lo = (1 − t) A.max + t B.min.
  return moving_box_meets(from.max(), through.min() - from.max(), from.min(),
                          through.max() - from.min(), obstacle, 1.0,
                          std::numeric_limits<double>::infinity());
}

std::vector<Box3> merge_boxes(std::vector<Box3> boxes, double tolerance) {
  std::erase_if(boxes, [](const Box3& b) { return b.isEmpty(); });
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < boxes.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < boxes.size() && !merged; ++j) {
        const Box3 u = boxes[i].merged(boxes[j]);
        if (surface_area(u) <=
            (1.0 + tolerance) * (surface_area(boxes[i]) + surface_area(boxes[j]))) {
          boxes[i] = u;
          boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
      }
  }
  return boxes;
}

bool segment_meets_box(const Vec3& origin, const Vec3& direction, double t_near, double t_far,
                       const Box3& box) {
  if (box.isEmpty()) return false;
  double t0 = t_near, t1 = t_far;
  for (int a = 0; a < 3; ++a) {
    const double o = origin[a], d = direction[a];
    if (d == 0.0) {
      if (o < box.min()[a] || o > box.max()[a]) return false;
      continue;
    }
    double ta = (box.min()[a] - o) / d, tb = (box.max()[a] - o) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

BoxSet::BoxSet(std::vector<Box3> boxes) : boxes_(std::move(boxes)) {
  for (const Box3& b : boxes_) hull_.extend(b);
}

bool BoxSet::segment_meets(const Vec3& origin, const Vec3& direction, double t_near,
                           double t_far) const {
  if (!segment_meets_box(origin, direction, t_near, t_far, hull_)) return false;
  return std::any_of(boxes_.begin(), boxes_.end(), [&](const Box3& b) {
    return segment_meets_box(origin, direction, t_near, t_far, b);
  });
}

bool BoxSet::segments_between_meet(const Box3& a, const Box3& b) const {
  if (!imrad::segments_between_meet(a, b, hull_)) return false;
  return std::any_of(boxes_.begin(), boxes_.end(),
                     [&](const Box3& o) { return imrad::segments_between_meet(a, b, o); });
}

bool rays_along_meet(const Box3& from, const Vec3& direction, const Box3& obstacle) {
  if (from.isEmpty() || obstacle.isEmpty()) return false;
  return moving_box_meets(from.min(), direction, from.max(), direction, obstacle, 0.0,
                          std::numeric_limits<double>::infinity());
}

}  // namespace imrad
