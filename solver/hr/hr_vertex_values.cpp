#include "solver/hr/hr_vertex_values.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/geometry/polygon_split.hpp"

namespace imrad {
namespace {

// A uniform grid over the surface's plane holding, per cell, the leaves whose bounding box
// (grown by the tolerance) overlaps it: a vertex only tests the leaves of its own cell.
class LeafGrid {
 public:
  LeafGrid(const std::vector<const Polygon*>& leaves, const Vec3& normal, double tolerance_m) {
    const Vec3 seed = std::abs(normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    u_ = normal.cross(seed).normalized();
    v_ = normal.cross(u_);
    double area_m2 = 0.0;
    lo_ = Vec2(1e300, 1e300);
    Vec2 hi(-1e300, -1e300);
    for (const Polygon* p : leaves) {
      area_m2 += polygon_area(*p);
      for (const Vec3& q : *p) {
        lo_ = lo_.cwiseMin(project(q));
        hi = hi.cwiseMax(project(q));
      }
    }
    lo_ -= Vec2::Constant(2.0 * tolerance_m);
    hi += Vec2::Constant(2.0 * tolerance_m);
    // About one leaf per cell on average, at most 1024 cells a side.
    const double n = static_cast<double>(std::max<std::size_t>(leaves.size(), 1));
    cell_m_ = std::max({std::sqrt(area_m2 / n), (hi - lo_).maxCoeff() / 1024.0, 1e-9});
    nx_ = static_cast<int>(std::ceil((hi.x() - lo_.x()) / cell_m_)) + 1;
    ny_ = static_cast<int>(std::ceil((hi.y() - lo_.y()) / cell_m_)) + 1;
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
    for (std::size_t i = 0; i < leaves.size(); ++i) {
      Vec2 a(1e300, 1e300), b(-1e300, -1e300);
      for (const Vec3& q : *leaves[i]) {
        a = a.cwiseMin(project(q));
        b = b.cwiseMax(project(q));
      }
      a -= Vec2::Constant(tolerance_m);
      b += Vec2::Constant(tolerance_m);
      const auto [x0, y0] = cell(a);
      const auto [x1, y1] = cell(b);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) cells_[index(x, y)].push_back(static_cast<std::int32_t>(i));
    }
  }

  const std::vector<std::int32_t>& near(const Vec3& q) const {
    const auto [x, y] = cell(project(q));
    return cells_[index(x, y)];
  }

 private:
  Vec2 project(const Vec3& q) const { return Vec2(q.dot(u_), q.dot(v_)); }
  std::pair<int, int> cell(const Vec2& p) const {
    const auto clamp = [](double t, int n) {
      return std::clamp(static_cast<int>(std::floor(t)), 0, n - 1);
    };
    return {clamp((p.x() - lo_.x()) / cell_m_, nx_), clamp((p.y() - lo_.y()) / cell_m_, ny_)};
  }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(x);
  }

  Vec3 u_, v_;
  Vec2 lo_;
  double cell_m_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::int32_t>> cells_;
};

// The angle `polygon` covers around `q` (q in its closure): its interior angle when q is one
// of its corners, π on an edge, 2π inside.
double covered_angle(const Polygon& polygon, const Vec3& normal, const Vec3& q,
                     double tolerance_m) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    if ((polygon[i] - q).norm() > tolerance_m) continue;
    const Vec3 a = polygon[(i + n - 1) % n] - polygon[i];
    const Vec3 b = polygon[(i + 1) % n] - polygon[i];
    return std::atan2(a.cross(b).norm(), a.dot(b));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 edge = polygon[(i + 1) % n] - polygon[i];
    const double length = edge.norm();
    if (length > 0.0 && std::abs(normal.cross(edge).dot(q - polygon[i]) / length) <= tolerance_m)
      return std::numbers::pi;
  }
  return 2.0 * std::numbers::pi;
}

}  // namespace

VertexStencils vertex_stencils(const std::vector<const Polygon*>& leaves, const Vec3& normal,
                               double tolerance_m) {
  VertexStencils out;
  out.offsets.push_back(0);
  if (leaves.empty()) return out;
  const LeafGrid grid(leaves, normal, tolerance_m);
  for (std::size_t i = 0; i < leaves.size(); ++i)
    for (const Vec3& q : *leaves[i]) {
      const std::size_t first = out.leaf.size();
      double total = 0.0;
      for (const std::int32_t j : grid.near(q)) {
        const Polygon& p = *leaves[static_cast<std::size_t>(j)];
        if (!contains_point(p, normal, q, tolerance_m)) continue;
        const double angle = covered_angle(p, normal, q, tolerance_m);
        out.leaf.push_back(j);
        out.weight.push_back(angle);
        total += angle;
      }
      if (total > 0.0) {
        for (std::size_t k = first; k < out.weight.size(); ++k) out.weight[k] /= total;
      } else {  // cannot happen (q is a vertex of leaf i); keep the leaf's own value
        out.leaf.push_back(static_cast<std::int32_t>(i));
        out.weight.push_back(1.0);
      }
      out.offsets.push_back(out.leaf.size());
    }
  return out;
}

}  // namespace imrad
