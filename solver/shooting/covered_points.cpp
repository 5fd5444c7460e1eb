#include "solver/shooting/covered_points.hpp"

#include <algorithm>

#include "solver/geometry/coplanar_overlap.hpp"

namespace imrad {

void CoveredPointsIlluminance::evaluate(std::span<const Vec3> points, std::span<double> out) {
  const auto bands = static_cast<std::size_t>(band_count());
  visible_.clear();
  visible_index_.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool covered = std::any_of(covering_.begin(), covering_.end(), [&](const Polygon& p) {
      return inside_convex(p, normal_, points[i], tolerance_m_);
    });
    if (covered) {
      std::fill_n(out.begin() + static_cast<std::ptrdiff_t>(i * bands), bands, 0.0);
    } else {
      visible_.push_back(points[i]);
      visible_index_.push_back(i);
    }
  }
  if (visible_.empty()) return;
  visible_out_.assign(visible_.size() * bands, 0.0);
  inner_.evaluate(visible_, visible_out_);
  for (std::size_t k = 0; k < visible_.size(); ++k)
    std::copy_n(visible_out_.begin() + static_cast<std::ptrdiff_t>(k * bands), bands,
                out.begin() + static_cast<std::ptrdiff_t>(visible_index_[k] * bands));
}

}  // namespace imrad
