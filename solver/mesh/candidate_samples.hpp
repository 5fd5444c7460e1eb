#pragma once
// The extra sample points of the refinement criterion (paper §2.2).
#include <vector>

#include "solver/geometry/polygon.hpp"

namespace imrad {

// Deterministic candidate sample points inside a convex polygon (Halton 2,3 over its bounding
// rectangle in the plane), `count` of them at most, from `attempts` tries.
std::vector<Vec3> candidate_samples(const Polygon& polygon, const Vec3& normal, int attempts);

}  // namespace imrad
