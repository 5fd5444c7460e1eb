#include "io/scene/transform.hpp"

namespace imrad::scene_io {

Transform parse_transform(const JsonRef& node) {
  node.check_keys({"scale", "rotate_deg", "translate"});
  Vec3 scale = Vec3::Ones();
  if (const auto s = node.find("scale")) {
    if (s->is_number()) {
      const double factor = s->number();
      if (factor == 0.0) s->fail_expected("a non-zero number or an array of 3 non-zero numbers");
      scale = Vec3::Constant(factor);
    } else {
      if (!s->is_array()) s->fail_expected("a non-zero number or an array of 3 non-zero numbers");
      scale = s->vec3();
      if ((scale.array() == 0.0).any())
        s->fail_expected("a non-zero number or an array of 3 non-zero numbers");
    }
  }
  Transform transform;
  const Vec3 angles_deg = node.has("rotate_deg") ? node.at("rotate_deg").vec3() : Vec3::Zero();
  transform.linear = rotation_xyz_deg(angles_deg) * scale.asDiagonal();
  if (node.has("translate")) transform.translation = node.at("translate").vec3();
  transform.mirrors = scale.prod() < 0.0;
  return transform;
}

}  // namespace imrad::scene_io
