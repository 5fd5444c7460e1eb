#pragma once
// The vertices of a mesh being built, by position and region. Patches share a corner they
// reach through different parents; but across a discontinuity split where the value jumps,
// each side is a region of its own and a corner on the line has a value per side. A patch
// takes a vertex made in its own region or in one that contains it.
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "solver/mesh/vertex_key.hpp"

namespace imrad {

class RegionVertexCache {
 public:
  static constexpr std::uint32_t kWhole = 0;  // the region of the roots

  std::uint32_t new_region(std::uint32_t parent) {
    parents_.push_back(parent);
    return static_cast<std::uint32_t>(parents_.size() - 1);
  }

  // The vertex at `position` usable in `region`, -1 when none.
  std::int32_t find(const Vec3& position, std::uint32_t region) const {
    const auto [first, last] = map_.equal_range(vertex_key(position));
    for (auto it = first; it != last; ++it)
      if (contains(it->second.first, region)) return it->second.second;
    return -1;
  }

  void add(const Vec3& position, std::uint32_t region, std::int32_t id) {
    map_.emplace(vertex_key(position), std::make_pair(region, id));
  }

 private:
  bool contains(std::uint32_t outer, std::uint32_t region) const {
    while (region != outer && region != kWhole) region = parents_[region];
    return region == outer;
  }

  std::unordered_multimap<VertexKey, std::pair<std::uint32_t, std::int32_t>, VertexKeyHash> map_;
  std::vector<std::uint32_t> parents_{kWhole};
};

}  // namespace imrad
