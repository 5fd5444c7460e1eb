#pragma once
// Small scenes and helpers built in code for solver tests (no io involved).
#include <cmath>
#include <numbers>

#include "solver/geometry/polygon.hpp"
#include "solver/photometry/intensity_distribution.hpp"
#include "solver/raycast/ray_caster.hpp"
#include "solver/scene/scene.hpp"

namespace imrad::testing {

// An axis-aligned rectangle in the plane z = height, facing +z (up) or -z (down).
inline Polygon rect_z(double x0, double y0, double x1, double y1, double z, bool facing_up) {
  if (facing_up) return {Vec3(x0, y0, z), Vec3(x1, y0, z), Vec3(x1, y1, z), Vec3(x0, y1, z)};
  return {Vec3(x0, y0, z), Vec3(x0, y1, z), Vec3(x1, y1, z), Vec3(x1, y0, z)};
}

// A ray caster that never finds anything in the way.
class EmptyRayCaster final : public RayCaster {
 public:
  void occluded(std::span<const ShadowRay> rays, std::span<std::uint8_t> blocked) const override {
    for (std::size_t i = 0; i < rays.size(); ++i) blocked[i] = 0;
  }
  void intersect(std::span<const ShadowRay> rays, std::span<RayHit> hits) const override {
    for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = RayHit{};
  }
  std::uint64_t rays_cast() const override { return 0; }
  std::uint64_t memory_bytes() const override { return 0; }
};

}  // namespace imrad::testing

namespace imrad::testing {

inline InputSurface make_surface(int id, const Polygon& polygon, int layer, int material) {
  InputSurface s;
  s.id = id;
  s.vertices = polygon;
  s.normal = polygon_normal(polygon);
  s.area_m2 = polygon_area(polygon);
  s.convex_pieces = {polygon};
  s.layer = layer;
  s.material = material;
  s.origin = "test:" + std::to_string(id);
  return s;
}

// The six inward faces of [0,w]×[0,d]×[0,h], one layer per face when `layer_per_face`, else
// one layer "box"; every face of material 0.
inline void add_inward_box(Scene& scene, double w, double d, double h, bool layer_per_face) {
  const std::vector<Polygon> faces = {{Vec3(0, 0, 0), Vec3(w, 0, 0), Vec3(w, d, 0), Vec3(0, d, 0)},
                                      {Vec3(0, 0, h), Vec3(0, d, h), Vec3(w, d, h), Vec3(w, 0, h)},
                                      {Vec3(0, 0, 0), Vec3(0, 0, h), Vec3(w, 0, h), Vec3(w, 0, 0)},
                                      {Vec3(0, d, 0), Vec3(w, d, 0), Vec3(w, d, h), Vec3(0, d, h)},
                                      {Vec3(0, 0, 0), Vec3(0, d, 0), Vec3(0, d, h), Vec3(0, 0, h)},
                                      {Vec3(w, 0, 0), Vec3(w, 0, h), Vec3(w, d, h), Vec3(w, d, 0)}};
  const char* names[] = {"floor", "ceiling", "wall_s", "wall_n", "wall_w", "wall_e"};
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const std::string layer = layer_per_face ? names[i] : "box";
    int index = scene.find_layer(layer);
    if (index < 0) {
      scene.layers.push_back(Layer{layer});
      index = static_cast<int>(scene.layers.size() - 1);
    }
    scene.surfaces.push_back(
        make_surface(static_cast<int>(scene.surfaces.size()), faces[i], index, 0));
  }
}

// Form factor between parallel directly opposed rectangles a × b at distance c (Howell C-11).
inline double parallel_plates(double a, double b, double c) {
  const double X = a / c, Y = b / c;
  const double x1 = std::sqrt(1 + X * X), y1 = std::sqrt(1 + Y * Y);
  return 2 / (std::numbers::pi * X * Y) *
         (std::log(x1 * y1 / std::sqrt(1 + X * X + Y * Y)) + X * y1 * std::atan(X / y1) +
          Y * x1 * std::atan(Y / x1) - X * std::atan(X) - Y * std::atan(Y));
}

inline Scene grey_scene() {
  Scene scene;
  scene.name = "test";
  scene.spectrum.bands_nm = {555};
  scene.spectrum.photopic_weights = {1.0};
  return scene;
}

inline void add_isotropic(Scene& scene, const Vec3& position, double candela,
                          const std::string& layer) {
  scene.layers.push_back(Layer{layer});
  Luminaire l;
  l.name = layer;
  l.layer = static_cast<int>(scene.layers.size() - 1);
  l.photometry = isotropic_photometry(candela);
  l.position = position;
  l.spectrum.assign(scene.spectrum.bands_nm.size(), 1.0);
  scene.luminaires.push_back(std::move(l));
}

}  // namespace imrad::testing
