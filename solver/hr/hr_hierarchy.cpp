#include "solver/hr/hr_hierarchy.hpp"

#include "solver/geometry/polygon_split.hpp"

namespace imrad {

const std::vector<std::int32_t>& HrHierarchy::surface_roots(int surface) const {
  static const std::vector<std::int32_t> none;
  const auto s = static_cast<std::size_t>(surface);
  return s < surface_roots_.size() ? surface_roots_[s] : none;
}

void HrHierarchy::grow() {
  const std::size_t n = nodes_.size() * static_cast<std::size_t>(bands_);
  radiosity_.resize(n, 0.0);
  gathered_.resize(n, 0.0);
  irradiance_.resize(n, 0.0);
}

std::int32_t HrHierarchy::add_root(const Polygon& polygon, const Vec3& /*normal*/, int surface) {
  HrNode node;
  node.polygon = polygon;
  node.centroid = polygon_centroid(polygon);
  node.area_m2 = polygon_area(polygon);
  node.surface = surface;
  const auto id = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back(std::move(node));
  roots_.push_back(id);
  if (surface_roots_.size() <= static_cast<std::size_t>(surface))
    surface_roots_.resize(static_cast<std::size_t>(surface) + 1);
  surface_roots_[static_cast<std::size_t>(surface)].push_back(id);
  grow();
  return id;
}

std::int32_t HrHierarchy::subdivide(std::int32_t n, const Vec3& normal) {
  if (!node(n).leaf()) return node(n).first_child;
  const PolygonSplit split = split_across_longest_edge(node(n).polygon, normal);
  const auto first = static_cast<std::int32_t>(nodes_.size());
  for (const Polygon* p : {&split.first, &split.second}) {
    HrNode child;
    child.polygon = *p;
    child.centroid = polygon_centroid(*p);
    child.area_m2 = polygon_area(*p);
    child.surface = node(n).surface;
    child.parent = n;
    child.depth = node(n).depth + 1;
    nodes_.push_back(std::move(child));
  }
  nodes_[static_cast<std::size_t>(n)].first_child = first;
  grow();
  // Children start from the parent's radiosity (HSA: the push of a new level).
  for (std::int32_t c : {first, first + 1})
    for (int b = 0; b < bands_; ++b)
      radiosity(c)[static_cast<std::size_t>(b)] = radiosity(n)[static_cast<std::size_t>(b)];
  return first;
}

std::uint64_t HrHierarchy::memory_bytes() const {
  std::uint64_t bytes = nodes_.size() * sizeof(HrNode);
  for (const HrNode& n : nodes_) bytes += n.polygon.size() * sizeof(Vec3);
  bytes += (radiosity_.size() + gathered_.size() + irradiance_.size()) * sizeof(double);
  return bytes;
}

}  // namespace imrad
