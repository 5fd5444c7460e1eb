#include "viz/base/camera_preset.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

#include "io/input_error.hpp"

namespace imrad {
namespace {

const char* const kCameraUsage =
    "expected fit, top, front, iso or pos=x,y,z:target=x,y,z[:up=x,y,z][:fov=deg]";

[[noreturn]] void fail(const std::string& text, const std::string& why) {
  throw InputError("--camera '" + text + "': " + why + " (" + kCameraUsage + ")");
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

double parse_number(const std::string& text, const std::string& whole) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
    fail(whole, "'" + text + "' is not a number");
  }
  return value;
}

Vec3 parse_vec3(const std::string& text, const std::string& whole) {
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() != 3) fail(whole, "'" + text + "' is not x,y,z");
  return {parse_number(parts[0], whole), parse_number(parts[1], whole),
          parse_number(parts[2], whole)};
}

double deg_to_rad(double deg) {
  return deg * std::numbers::pi / 180.0;
}

// Any up vector not parallel to the view, made orthogonal to it.
Vec3 orthogonal_up(const Vec3& up, const Vec3& to_camera) {
  Vec3 u = up - up.dot(to_camera) * to_camera;
  if (u.norm() < 1e-9) u = Vec3::UnitY() - Vec3::UnitY().dot(to_camera) * to_camera;
  return u.normalized();
}

}  // namespace

CameraSpec parse_camera_spec(const std::string& text) {
  CameraSpec spec;
  const std::pair<const char*, CameraPreset> presets[] = {{"fit", CameraPreset::fit},
                                                          {"top", CameraPreset::top},
                                                          {"front", CameraPreset::front},
                                                          {"iso", CameraPreset::iso}};
  for (const auto& [name, preset] : presets) {
    if (text == name) {
      spec.preset = preset;
      return spec;
    }
  }

  spec.preset = CameraPreset::custom;
  bool has_pos = false, has_target = false;
  for (const std::string& item : split(text, ':')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) fail(text, "'" + item + "' is not key=value");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "pos") {
      spec.position = parse_vec3(value, text);
      has_pos = true;
    } else if (key == "target") {
      spec.target = parse_vec3(value, text);
      has_target = true;
    } else if (key == "up") {
      spec.up = parse_vec3(value, text);
    } else if (key == "fov") {
      spec.fov_deg = parse_number(value, text);
      if (!(spec.fov_deg > 0.0 && spec.fov_deg < 180.0)) fail(text, "fov must be in (0, 180)");
    } else {
      fail(text, "unknown key '" + key + "'");
    }
  }
  if (!has_pos || !has_target) fail(text, "pos and target are both needed");
  const Vec3 view = spec.target - spec.position;
  if (view.norm() == 0.0) fail(text, "pos and target coincide");
  if (spec.up.cross(view).norm() <= 1e-9 * spec.up.norm() * view.norm()) {
    fail(text, "up is zero or parallel to the view direction");
  }
  return spec;
}

Vec3 preset_direction(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::top:
      return Vec3::UnitZ();
    case CameraPreset::front:
      return -Vec3::UnitY();  // the camera stands at −y and looks towards +y
    case CameraPreset::iso:
      return Vec3(1.0, -1.0, 1.0).normalized();
    case CameraPreset::fit:
    case CameraPreset::custom:
      break;
  }
  // A three-quarter view: 30° round from the front, 35° above the horizon.
  const double azimuth = deg_to_rad(30.0), elevation = deg_to_rad(35.0);
  return {std::sin(azimuth) * std::cos(elevation), -std::cos(azimuth) * std::cos(elevation),
          std::sin(elevation)};
}

CameraPose place_camera(const CameraSpec& spec, const Bounds3& bounds, double aspect) {
  CameraPose pose;
  pose.view_angle_deg = spec.fov_deg;
  if (spec.preset == CameraPreset::custom) {
    pose.position = spec.position;
    pose.focal_point = spec.target;
    pose.view_up = orthogonal_up(spec.up, (spec.position - spec.target).normalized());
    return pose;
  }
  const Bounds3 box = bounds.valid() ? bounds : Bounds3{Vec3::Zero(), Vec3::Ones()};
  const Vec3 to_camera = preset_direction(spec.preset);
  const Vec3 up =
      orthogonal_up(spec.preset == CameraPreset::top ? Vec3::UnitY() : spec.up, to_camera);
  const Vec3 right = up.cross(to_camera);
  const Vec3 centre = 0.5 * (box.min + box.max);
  // The image keeps a margin: the outermost corner lands at 1/kMargin of the half-width.
  const double margin = 1.06;
  const double tan_v = std::tan(0.5 * deg_to_rad(spec.fov_deg)) / margin;
  const double tan_h = tan_v * (aspect > 0.0 ? aspect : 1.0);

  // Corner c (relative to the centre) is in view when |c·right| ≤ (d − c·to_camera)·tan_h and
  // |c·up| ≤ (d − c·to_camera)·tan_v; d is the smallest distance meeting that for all corners.
  double distance = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p((corner & 1) ? box.max.x() : box.min.x(), (corner & 2) ? box.max.y() : box.min.y(),
                 (corner & 4) ? box.max.z() : box.min.z());
    const Vec3 c = p - centre;
    const double depth = c.dot(to_camera);
    distance = std::max(
        {distance, depth + std::abs(c.dot(right)) / tan_h, depth + std::abs(c.dot(up)) / tan_v});
  }
  distance = std::max(distance, 1e-6 + (box.max - box.min).norm() * 0.5);
  pose.position = centre + distance * to_camera;
  pose.focal_point = centre;
  pose.view_up = up;
  return pose;
}

}  // namespace imrad
