#pragma once
// Values at a point of a convex polygon from the values at its vertices. The solution is linear
// on each patch, so the interpolation must reproduce a linear field exactly; mean value
// coordinates do (and, unlike a fan of triangles, do not depend on which vertex comes first).
#include <span>

#include "solver/geometry/polygon.hpp"

namespace imrad {

// Mean value coordinates (Floater 2003, in the signed form of Hormann & Floater 2006, so points
// just outside the polygon — a ray hit on an edge, in float — extrapolate linearly too).
// `normal` is the polygon's unit normal; `point` is projected onto its plane. On a vertex or an
// edge the value is that vertex's or the edge's linear interpolation. values.size() must equal
// polygon.size().
double interpolate_on_polygon(const Polygon& polygon, const Vec3& normal,
                              std::span<const double> values, const Vec3& point);

}  // namespace imrad
