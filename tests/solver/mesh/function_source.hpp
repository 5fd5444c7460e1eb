#pragma once
// A PointIlluminance from a closed-form function of the point (one band), counting what it
// evaluates: the mesh tests' stand-in for an emitting layer.
#include <functional>

#include "solver/mesh/mesh_builder.hpp"

namespace imrad::testing {

class FunctionSource final : public PointIlluminance {
 public:
  explicit FunctionSource(std::function<double(const Vec3&)> f) : f_(std::move(f)) {}
  int band_count() const override { return 1; }
  void evaluate(std::span<const Vec3> points, std::span<double> out) override {
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = f_(points[i]);
    evaluated += points.size();
  }
  std::size_t evaluated = 0;

 private:
  std::function<double(const Vec3&)> f_;
};

}  // namespace imrad::testing
