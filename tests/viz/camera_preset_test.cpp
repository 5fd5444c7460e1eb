#include "viz/base/camera_preset.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "io/input_error.hpp"

namespace imrad {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_camera_spec(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// Where a world point lands in the view: x, y in units of the half-width / half-height of the
// image (|x|, |y| ≤ 1 is inside), z its distance in front of the camera.
Vec3 project(const CameraPose& pose, double aspect, const Vec3& p) {
  const Vec3 back = (pose.position - pose.focal_point).normalized();
  const Vec3 right = pose.view_up.cross(back);
  const Vec3 d = p - pose.position;
  const double depth = -d.dot(back);
  const double tan_v = std::tan(0.5 * pose.view_angle_deg * std::numbers::pi / 180.0);
  return {d.dot(right) / (depth * tan_v * aspect), d.dot(pose.view_up) / (depth * tan_v), depth};
}

TEST(CameraSpec, ParsesPresetsAndExplicitPoses) {
  EXPECT_EQ(parse_camera_spec("fit").preset, CameraPreset::fit);
  EXPECT_EQ(parse_camera_spec("top").preset, CameraPreset::top);
  EXPECT_EQ(parse_camera_spec("front").preset, CameraPreset::front);
  EXPECT_EQ(parse_camera_spec("iso").preset, CameraPreset::iso);

  const CameraSpec spec = parse_camera_spec("target=1,2,0.5:pos=-1,-2,1.5:up=0,0,2:fov=45");
  EXPECT_EQ(spec.preset, CameraPreset::custom);
  EXPECT_EQ(spec.position, Vec3(-1, -2, 1.5));
  EXPECT_EQ(spec.target, Vec3(1, 2, 0.5));
  EXPECT_EQ(spec.up, Vec3(0, 0, 2));
  EXPECT_EQ(spec.fov_deg, 45.0);

  const CameraSpec minimal = parse_camera_spec("pos=0,0,5:target=0,1,0");
  EXPECT_EQ(minimal.up, Vec3::UnitZ());  // the defaults
  EXPECT_EQ(minimal.fov_deg, 30.0);
}

TEST(CameraSpec, RejectsMalformedPosesWithOneLine) {
  EXPECT_NE(error_of("side").find("'side' is not key=value"), std::string::npos);
  EXPECT_NE(error_of("pos=0,0,1").find("pos and target are both needed"), std::string::npos);
  EXPECT_NE(error_of("pos=0,0:target=1,1,1").find("'0,0' is not x,y,z"), std::string::npos);
  EXPECT_NE(error_of("pos=0,0,x:target=1,1,1").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(error_of("pos=0,0,1:target=0,0,0:zoom=2").find("unknown key 'zoom'"),
            std::string::npos);
  EXPECT_NE(error_of("pos=0,0,1:target=0,0,1").find("coincide"), std::string::npos);
  EXPECT_NE(error_of("pos=0,0,1:target=0,0,0").find("parallel"), std::string::npos);  // up = z
  EXPECT_NE(error_of("pos=0,0,1:target=1,0,0:fov=180").find("fov must be in (0, 180)"),
            std::string::npos);
  EXPECT_EQ(error_of("pos=0,0,1:target=1,0,0:fov=nan").find('\n'), std::string::npos);
  EXPECT_NE(error_of("pos=0,0,1:target=1,0,0:fov=nan").find("is not a number"), std::string::npos);
}

TEST(CameraPlacement, PresetsLookFromTheirSidesAtTheCentre) {
  const Bounds3 room{Vec3(0, 0, 0), Vec3(4, 3, 2.8)};
  const Vec3 centre(2, 1.5, 1.4);
  const CameraPose top = place_camera(parse_camera_spec("top"), room, 1.6);
  EXPECT_TRUE(top.focal_point.isApprox(centre));
  EXPECT_NEAR((top.position - centre).normalized().dot(Vec3::UnitZ()), 1.0, 1e-12);
  EXPECT_NEAR(top.view_up.dot(Vec3::UnitY()), 1.0, 1e-12);  // north up, as on a plan

  const CameraPose front = place_camera(parse_camera_spec("front"), room, 1.6);
  EXPECT_NEAR((front.focal_point - front.position).normalized().dot(Vec3::UnitY()), 1.0, 1e-12);
  EXPECT_NEAR(front.view_up.dot(Vec3::UnitZ()), 1.0, 1e-12);

  const CameraPose iso = place_camera(parse_camera_spec("iso"), room, 1.6);
  EXPECT_TRUE((iso.position - centre).normalized().isApprox(Vec3(1, -1, 1).normalized()));

  const CameraPose fit = place_camera(parse_camera_spec("fit"), room, 1.6);
  const Vec3 from = (fit.position - centre).normalized();
  EXPECT_GT(from.z(), 0.3);  // above, in front, to the right
  EXPECT_LT(from.y(), -0.3);
  EXPECT_GT(from.x(), 0.1);
  for (const CameraPose& pose : {top, front, iso, fit}) {
    EXPECT_NEAR(pose.view_up.norm(), 1.0, 1e-12);
    EXPECT_NEAR(pose.view_up.dot((pose.position - pose.focal_point).normalized()), 0.0, 1e-12);
  }
}

TEST(CameraPlacement, PresetsFrameEveryCornerTightly) {
  const Bounds3 boxes[] = {{Vec3(0, 0, 0), Vec3(4, 3, 2.8)},
                           {Vec3(-2, -2, 0), Vec3(2, 2, 0)},  // a flat floor
                           {Vec3(0, 0, 0), Vec3(20, 1, 1)}};
  for (const Bounds3& box : boxes) {
    for (const char* name : {"fit", "top", "front", "iso"}) {
      for (const double aspect : {0.6, 1.0, 1.8}) {
        const CameraPose pose = place_camera(parse_camera_spec(name), box, aspect);
        double extent = 0.0;
        for (int corner = 0; corner < 8; ++corner) {
          const Vec3 p((corner & 1) ? box.max.x() : box.min.x(),
                       (corner & 2) ? box.max.y() : box.min.y(),
                       (corner & 4) ? box.max.z() : box.min.z());
          const Vec3 q = project(pose, aspect, p);
          EXPECT_GT(q.z(), 0.0) << name;
          extent = std::max({extent, std::abs(q.x()), std::abs(q.y())});
        }
        // The outermost corner sits exactly at the 6 % margin: inside the view, and not
        // framed from needlessly far away (1e-9: rounding in the projection).
        EXPECT_NEAR(extent, 1.0 / 1.06, 1e-9) << name << " aspect " << aspect;
      }
    }
  }
}

TEST(CameraPlacement, ExplicitPosesAreKeptWithAnOrthogonalUp) {
  const CameraSpec spec = parse_camera_spec("pos=1,1,1.6:target=3,2,1.2:up=0,0,1:fov=60");
  const CameraPose pose = place_camera(spec, Bounds3{Vec3::Zero(), Vec3::Ones()}, 1.5);
  EXPECT_EQ(pose.position, Vec3(1, 1, 1.6));
  EXPECT_EQ(pose.focal_point, Vec3(3, 2, 1.2));
  EXPECT_EQ(pose.view_angle_deg, 60.0);
  EXPECT_NEAR(pose.view_up.dot((pose.focal_point - pose.position).normalized()), 0.0, 1e-12);
  EXPECT_GT(pose.view_up.z(), 0.9);
}

}  // namespace
}  // namespace imrad
