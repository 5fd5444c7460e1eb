#pragma once
// Patch corners as hash keys on a 1 µm grid: a corner reached through different parents (or
// in two meshes of one surface) is one vertex.
#include <cmath>
#include <cstdint>
#include <functional>

#include "solver/geometry/vec.hpp"

namespace imrad {

struct VertexKey {
  std::int64_t x, y, z;
  bool operator==(const VertexKey&) const = default;
};

struct VertexKeyHash {
  std::size_t operator()(const VertexKey& k) const {
    return static_cast<std::size_t>(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
  }
};

inline VertexKey vertex_key(const Vec3& p) {
  return VertexKey{std::llround(p.x() * 1e6), std::llround(p.y() * 1e6), std::llround(p.z() * 1e6)};
}

}  // namespace imrad
