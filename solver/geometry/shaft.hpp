#pragma once
// Shaft tests (after Haines & Wallace's shaft culling): can an obstacle's box meet a segment
// (or a ray) between two boxes? Exact for the boxes: the convex hull of boxes A and B is the
// union over t in [0, 1] of the boxes (1 − t) A + t B, whose bounds are linear in t, so the
// test is an intersection of intervals of t. A false answer proves no segment is cut.
#include <span>
#include <vector>

#include "solver/geometry/vec.hpp"

namespace imrad {

using Box3 = Eigen::AlignedBox3d;

// Whether a segment from a point of `a` to a point of `b` can pass through `obstacle`.
bool segments_between_meet(const Box3& a, const Box3& b, const Box3& obstacle);

// Whether a ray from a point of `from` through a point of `through`, continued beyond it to
// infinity, can pass through `obstacle` (daylight entering by an opening).
bool rays_through_meet(const Box3& from, const Box3& through, const Box3& obstacle);

// Whether a ray from a point of `from` along `direction` can pass through `obstacle` (a
// parallel beam: the sun).
bool rays_along_meet(const Box3& from, const Vec3& direction, const Box3& obstacle);

// Boxes merged, two at a time, where the union's surface area is within `tolerance` of the
// two boxes' together: the faces of a box-shaped object become its box (a segment crossing
// the union between them would cross a face anyway), while boxes apart or crossing (a table
// top and its legs, two bars of a cross) stay apart. Fewer boxes to test, every test still
// conservative (the union holds both).
std::vector<Box3> merge_boxes(std::vector<Box3> boxes, double tolerance = 0.05);

// Whether the open segment origin + t·direction, t in (t_near, t_far), meets `box` (the
// slabs' intervals of t intersected; t_far may be infinite).
bool segment_meets_box(const Vec3& origin, const Vec3& direction, double t_near, double t_far,
                       const Box3& box);

// Boxes tested as one: their hull first (a segment that misses it misses them all), then each.
class BoxSet {
 public:
  BoxSet() = default;
  explicit BoxSet(std::vector<Box3> boxes);
  bool empty() const { return boxes_.empty(); }
  std::span<const Box3> boxes() const { return boxes_; }
  // segment_meets_box and segments_between_meet against any of the boxes.
  bool segment_meets(const Vec3& origin, const Vec3& direction, double t_near, double t_far) const;
  bool segments_between_meet(const Box3& a, const Box3& b) const;

 private:
  std::vector<Box3> boxes_;
  Box3 hull_;
};

}  // namespace imrad
