#include "solver/geometry/rotation.hpp"

#include <cmath>
#include <numbers>

namespace imrad {
namespace {

// cos and sin of an angle in degrees, exact at multiples of 90° so boxes turned by a right
// angle stay axis-aligned to the last bit.
std::pair<double, double> cos_sin_deg(double angle_deg) {
  const double reduced = std::fmod(angle_deg, 360.0);
  const double turns = reduced / 90.0;
  if (turns == std::floor(turns)) {
    switch ((static_cast<int>(turns) % 4 + 4) % 4) {
      case 0:
        return {1.0, 0.0};
      case 1:
        return {0.0, 1.0};
      case 2:
        return {-1.0, 0.0};
      default:
        return {0.0, -1.0};
    }
  }
  const double radians = reduced * std::numbers::pi / 180.0;
  return {std::cos(radians), std::sin(radians)};
}

}  // namespace

Eigen::Matrix3d rotation_xyz_deg(const Vec3& angles_deg) {
  const auto [cx, sx] = cos_sin_deg(angles_deg.x());
  const auto [cy, sy] = cos_sin_deg(angles_deg.y());
  const auto [cz, sz] = cos_sin_deg(angles_deg.z());
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, cx, -sx, 0, sx, cx;
  ry << cy, 0, sy, 0, 1, 0, -sy, 0, cy;
  rz << cz, -sz, 0, sz, cz, 0, 0, 0, 1;
  return rz * ry * rx;
}

}  // namespace imrad
