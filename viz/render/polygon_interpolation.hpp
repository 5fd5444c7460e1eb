#pragma once
// Values at a point of a convex polygon from the values at its vertices, as the solver
// reconstructs them: Wachspress coordinates (InteractionMesh::interpolate), linear on
// triangles and bilinear on rectangles. A result cell is a patch of the union of a surface's
// trees, lying inside one leaf of each interaction mesh, so on rectangles (and triangles)
// interpolating its vertex values reproduces every mesh's reconstruction exactly.
#include <span>

#include "solver/geometry/polygon.hpp"

namespace imrad {

// Wachspress coordinates in product form (w_i = C_i · Π_{j ∉ {i−1, i}} A_j, with C_i the
// corner triangle's area and A_j the area of the point and edge j), which has no division by
// the point's distance to the edges: continuous on the edges and extrapolating smoothly just
// outside the polygon (a ray hit on an edge, in float). `normal` is the polygon's unit
// normal; `point` is projected onto its plane. Vertices where the polygon does not turn are
// left out. values.size() must equal polygon.size().
double interpolate_on_polygon(const Polygon& polygon, const Vec3& normal,
                              std::span<const double> values, const Vec3& point);

}  // namespace imrad
