#pragma once
// Rotations by angles in degrees, as scene files give them (geometry transforms, "move").
#include <Eigen/Core>

#include "solver/geometry/vec.hpp"

namespace imrad {

// R = Rz · Ry · Rx: a point is turned about X first. Exact for multiples of 90°.
Eigen::Matrix3d rotation_xyz_deg(const Vec3& angles_deg);

}  // namespace imrad
