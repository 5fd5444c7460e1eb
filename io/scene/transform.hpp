#pragma once
// io-private: the "transform" of a geometry entry: scale, then rotate (about X, then Y, then Z,
// about the origin), then translate.
#include <Eigen/Core>

#include "io/scene/json_access.hpp"
#include "solver/geometry/rotation.hpp"
#include "solver/geometry/vec.hpp"

namespace imrad::scene_io {

struct Transform {
  Eigen::Matrix3d linear = Eigen::Matrix3d::Identity();
  Vec3 translation = Vec3::Zero();
  // An odd number of negative scale factors mirrors the geometry; faces then get their vertex
  // order reversed so their front stays on the same side of the material.
  bool mirrors = false;

  Vec3 apply(const Vec3& p) const { return linear * p + translation; }
};

using imrad::rotation_xyz_deg;  // solver/geometry/rotation.hpp (move changes use it too)

// {"scale": s | [sx, sy, sz], "rotate_deg": [rx, ry, rz], "translate": [x, y, z]}, all optional.
Transform parse_transform(const JsonRef& node);

}  // namespace imrad::scene_io
