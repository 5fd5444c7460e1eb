#pragma once
// A line on a receiver along which a sharp source's light is discontinuous (discontinuity
// meshing: Heckbert 1992; Lischinski, Tampieri and Greenberg 1992): the shadow boundary of a
// point source, where the illuminance jumps, or a limit of the sun's penumbra, where its
// slope does. The mesh builder splits patches along these lines instead of at their middle.
#include <vector>

#include "solver/geometry/vec.hpp"

namespace imrad {

struct DiscontinuityLine {
  Vec3 a = Vec3::Zero();  // a segment in the receiver's plane
  Vec3 b = Vec3::Zero();
  bool value_jump = false;  // the value, not only its slope, changes across the line
};

using DiscontinuityLines = std::vector<DiscontinuityLine>;

}  // namespace imrad
