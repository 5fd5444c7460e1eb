#pragma once
// Faces drawn over each other in one plane, facing the same way (a rug drawn on the floor, a
// face doubled by a CAD export): the ray caster cannot tell them apart, so both would receive
// and reflect the same light. Of each such pair one face covers the other: the smaller, or of
// two the same size the one drawn later (the higher id).
#include <span>
#include <vector>

#include "solver/geometry/polygon.hpp"

namespace imrad {

struct PlanarFace {
  int id = 0;
  Vec3 normal = Vec3::UnitZ();
  std::vector<Polygon> pieces;  // convex, counter-clockwise about `normal`
  double area_m2 = 0.0;
};

struct CoveredFace {
  int covered = 0;
  int covering = 0;
  double overlap_m2 = 0.0;
};

// Every pair whose planes lie within `plane_tolerance_m` of each other, whose normals agree
// and whose pieces overlap over more than a millionth of the smaller face; each pair once,
// ordered by (covered, covering).
std::vector<CoveredFace> find_covered_faces(std::span<const PlanarFace> faces,
                                            double plane_tolerance_m);

// The area of the intersection of two convex polygons in one plane (`b` counter-clockwise
// about `normal`; `a` is projected onto b's plane).
double convex_overlap_area(const Polygon& a, const Polygon& b, const Vec3& normal);

// Whether `point` lies inside convex `piece` (counter-clockwise about `normal`), within
// `tolerance_m` of its plane.
bool inside_convex(const Polygon& piece, const Vec3& normal, const Vec3& point, double tolerance_m);

}  // namespace imrad
