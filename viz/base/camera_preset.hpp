#pragma once
// Where the viewer's camera goes: named presets framed on the scene's bounds, or an explicit
// pose from --camera pos=x,y,z:target=x,y,z:up=x,y,z:fov=deg. Plain geometry, no VTK.
#include <string>

#include "solver/geometry/vec.hpp"

namespace imrad {

enum class CameraPreset { fit, top, front, iso, custom };

struct CameraSpec {
  CameraPreset preset = CameraPreset::fit;
  Vec3 position = Vec3::Zero();  // custom only
  Vec3 target = Vec3::Zero();    // custom only
  Vec3 up = Vec3::UnitZ();
  double fov_deg = 30.0;  // vertical view angle
};

struct CameraPose {
  Vec3 position, focal_point, view_up;  // view_up is unit and orthogonal to the view direction
  double view_angle_deg = 30.0;
};

struct Bounds3 {
  Vec3 min, max;
  bool valid() const { return (min.array() <= max.array()).all(); }
};

// Throws InputError naming --camera and what is expected.
CameraSpec parse_camera_spec(const std::string& text);

// The unit vector from the focal point towards the camera for a preset (not custom).
Vec3 preset_direction(CameraPreset preset);

// A preset looks at the centre of the bounds from the closest distance at which all eight
// corners are inside the view with a 6 % margin (aspect = width / height); custom poses are
// returned as given.
CameraPose place_camera(const CameraSpec& spec, const Bounds3& bounds, double aspect);

}  // namespace imrad
