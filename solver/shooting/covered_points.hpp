#pragma once
// A receiver's illuminance where part of it is covered by a face drawn over it in its plane
// (ReceiverSurface::covered_by): zero at the covered points, which are not evaluated at all,
// so the hidden part neither receives nor, through its IM, reflects light.
#include <vector>

#include "solver/mesh/mesh_builder.hpp"

namespace imrad {

class CoveredPointsIlluminance final : public PointIlluminance {
 public:
  CoveredPointsIlluminance(PointIlluminance& inner, const std::vector<Polygon>& covering_pieces,
                           const Vec3& normal, double plane_tolerance_m)
      : inner_(inner),
        covering_(covering_pieces),
        normal_(normal),
        tolerance_m_(plane_tolerance_m) {}

  int band_count() const override { return inner_.band_count(); }
  void evaluate(std::span<const Vec3> points, std::span<double> out) override;

 private:
  PointIlluminance& inner_;
  const std::vector<Polygon>& covering_;
  Vec3 normal_;
  double tolerance_m_;
  std::vector<Vec3> visible_;
  std::vector<std::size_t> visible_index_;
  std::vector<double> visible_out_;
};

}  // namespace imrad
