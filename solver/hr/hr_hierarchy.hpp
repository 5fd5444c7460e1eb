#pragma once
// The patch hierarchy of classical hierarchical radiosity (Hanrahan, Salzman & Aupperle 1991):
// one binary tree per convex piece of every receiving surface, split by imrad's one rule
// (polygon_split), created on demand as links are refined. Children are always adjacent
// (first_child, first_child + 1), so a tree converts to an emitter tree without copying rules.
#include <cstdint>
#include <span>
#include <vector>

#include "solver/geometry/polygon.hpp"

namespace imrad {

struct HrNode {
  Polygon polygon;
  Vec3 centroid;
  double area_m2 = 0.0;
  std::int32_t surface = -1;
  std::int32_t parent = -1;
  std::int32_t first_child = -1;  // -1: leaf
  std::int32_t depth = 0;
  bool leaf() const { return first_child < 0; }
};

class HrHierarchy {
 public:
  explicit HrHierarchy(int bands) : bands_(bands) {}

  int bands() const { return bands_; }
  std::size_t size() const { return nodes_.size(); }
  const HrNode& node(std::int32_t i) const { return nodes_[static_cast<std::size_t>(i)]; }
  const std::vector<std::int32_t>& roots() const { return roots_; }
  // Roots of one surface (its convex pieces).
  const std::vector<std::int32_t>& surface_roots(int surface) const;

  std::int32_t add_root(const Polygon& polygon, const Vec3& normal, int surface);
  // Children of a leaf (created once, the radiosity copied from the parent); returns the first.
  std::int32_t subdivide(std::int32_t node, const Vec3& normal);

  // Per-band values of every node: B (radiosity = exitance, lm/m²), the irradiance gathered by
  // its own links, and the irradiance it receives in total after push (its own + ancestors').
  std::span<double> radiosity(std::int32_t n) { return band_span(radiosity_, n); }
  std::span<const double> radiosity(std::int32_t n) const { return band_span(radiosity_, n); }
  std::span<double> gathered(std::int32_t n) { return band_span(gathered_, n); }
  std::span<double> irradiance(std::int32_t n) { return band_span(irradiance_, n); }
  std::span<const double> irradiance(std::int32_t n) const { return band_span(irradiance_, n); }

  std::uint64_t memory_bytes() const;

 private:
  template <class V>
  static auto band_span(V& values, std::int32_t n, int bands) {
    return std::span(values.data() + static_cast<std::size_t>(n) * static_cast<std::size_t>(bands),
                     static_cast<std::size_t>(bands));
  }
  std::span<double> band_span(std::vector<double>& v, std::int32_t n) {
    return band_span(v, n, bands_);
  }
  std::span<const double> band_span(const std::vector<double>& v, std::int32_t n) const {
    return band_span(v, n, bands_);
  }
  void grow();

  int bands_;
  std::vector<HrNode> nodes_;
  std::vector<std::int32_t> roots_;
  std::vector<std::vector<std::int32_t>> surface_roots_;
  std::vector<double> radiosity_, gathered_, irradiance_;
};

}  // namespace imrad
