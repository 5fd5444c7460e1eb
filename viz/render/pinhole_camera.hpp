#pragma once
// The rays of a luminance picture: a pinhole camera with a vertical view angle, the one a VTK
// camera has, so `imrad render` frames a pose as `imrad view` does. Plain geometry, no VTK.
#include "solver/geometry/vec.hpp"
#include "viz/base/camera_preset.hpp"

namespace imrad {

class PinholeCamera {
 public:
  // pose.view_up must be orthogonal to the view direction (place_camera makes it so).
  PinholeCamera(const CameraPose& pose, int width_px, int height_px);

  // The unit direction through image point (x, y): x from the left edge, y from the top edge,
  // in pixels; pixel (i, j) has its centre at (i + 0.5, j + 0.5).
  Vec3 direction(double x_px, double y_px) const;
  Vec3 pixel_centre_direction(int i, int j) const {
    return direction(static_cast<double>(i) + 0.5, static_cast<double>(j) + 0.5);
  }

  const Vec3& eye() const { return eye_; }
  const Vec3& forward() const { return forward_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Vec3 eye_, forward_, right_, up_;
  double tan_half_vertical_ = 0.0, tan_half_horizontal_ = 0.0;
  int width_ = 0, height_ = 0;
};

}  // namespace imrad
