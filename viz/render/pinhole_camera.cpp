#include "viz/render/pinhole_camera.hpp"

#include <cmath>
#include <numbers>

namespace imrad {

PinholeCamera::PinholeCamera(const CameraPose& pose, int width_px, int height_px)
    : eye_(pose.position),
      forward_((pose.focal_point - pose.position).normalized()),
      width_(width_px),
      height_(height_px) {
  up_ = (pose.view_up - pose.view_up.dot(forward_) * forward_).normalized();
  right_ = forward_.cross(up_);
  tan_half_vertical_ = std::tan(0.5 * pose.view_angle_deg * std::numbers::pi / 180.0);
  tan_half_horizontal_ =
      tan_half_vertical_ * static_cast<double>(width_px) / static_cast<double>(height_px);
}

Vec3 PinholeCamera::direction(double x_px, double y_px) const {
  // Image plane at distance 1: x ∈ [−tan_h, tan_h] left to right, y ∈ [tan_v, −tan_v] top down.
  const double sx = (2.0 * x_px / static_cast<double>(width_) - 1.0) * tan_half_horizontal_;
  const double sy = (1.0 - 2.0 * y_px / static_cast<double>(height_)) * tan_half_vertical_;
  return (forward_ + sx * right_ + sy * up_).normalized();
}

}  // namespace imrad
