#pragma once
// A solved scene for the `imrad render` tests: an inward box 3 m × 2 m × 2.5 m (ρ = 0.5) with
// a table top (ρ = 0.3, facing up) under an isotropic lamp, solved by the solver in the test
// and written as result.vtm, so the rendered values can be checked against the solution.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include "io/vtk/vtk_writer.hpp"
#include "solver/results/results_builder.hpp"
#include "solver/shooting/shooting.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad::render_test {

inline Scene box_with_table_scene() {
  Scene scene = testing::grey_scene();
  scene.name = "render_box";
  Material paint;
  paint.name = "paint";
  paint.reflectance = {0.5};
  Material wood;
  wood.name = "wood";
  wood.reflectance = {0.3};
  scene.materials = {paint, wood};
  testing::add_inward_box(scene, 3.0, 2.0, 2.5, false);
  scene.layers.push_back(Layer{"table"});
  scene.surfaces.push_back(testing::make_surface(static_cast<int>(scene.surfaces.size()),
                                                 testing::rect_z(1.0, 0.5, 2.0, 1.3, 0.75, true),
                                                 static_cast<int>(scene.layers.size() - 1), 1));
  testing::add_isotropic(scene, Vec3(1.1, 0.8, 1.7), 100.0, "lamp");
  scene.solver.relative_error = 0.05;
  scene.solver.convergence = 0.02;
  scene.solver.min_sample_distance = 0.1;
  return scene;
}

// The solved state, kept for the reference values.
struct SolvedScene {
  Scene scene;
  std::unique_ptr<ImState> state;
};

inline SolvedScene solve_box_with_table() {
  SolvedScene solved{box_with_table_scene(), nullptr};
  solved.state = std::make_unique<ImState>(solved.scene, solved.scene.solver);
  solve(*solved.state, ShootingOptions{});
  return solved;
}

inline void write_result(const ImState& state, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  write_vtm(build_result(state), dir / "result.vtm");
}

// The first front face a ray meets, by brute force over the input surfaces (no Embree): the
// reference the rendered pixels are compared with.
struct ReferenceHit {
  int surface = -1;
  Vec3 point = Vec3::Zero();
  double edge_distance_m = 0.0;  // from the point to the nearest edge of its surface
};

inline std::optional<ReferenceHit> first_front_hit(const Scene& scene, const Vec3& eye,
                                                   const Vec3& direction) {
  std::optional<ReferenceHit> best;
  double best_t = std::numeric_limits<double>::infinity();
  for (const InputSurface& s : scene.surfaces) {
    const double facing = s.normal.dot(direction);
    if (facing >= 0.0) continue;  // back faces are culled
    const double t = s.normal.dot(s.vertices[0] - eye) / facing;
    if (!(t > 0.0) || t >= best_t) continue;
    const Vec3 p = eye + t * direction;
    double edge = std::numeric_limits<double>::infinity();
    bool inside = true;
    for (std::size_t i = 0; i < s.vertices.size(); ++i) {
      const Vec3& a = s.vertices[i];
      const Vec3& b = s.vertices[(i + 1) % s.vertices.size()];
      const Vec3 along = (b - a).normalized();
      const double signed_distance = s.normal.cross(along).dot(p - a);  // > 0 inside (CCW)
      inside = inside && signed_distance >= 0.0;
      edge = std::min(edge, signed_distance);
    }
    if (!inside) continue;
    best_t = t;
    best = ReferenceHit{s.id, p, edge};
  }
  return best;
}

// The distance from a point of a surface to the nearest edge of the leaves holding it, over
// every layer's IM: the reconstruction is discontinuous across a leaf edge with a hanging
// vertex, so there the two sides may both be right.
inline double leaf_edge_distance_m(const ImState& state, int surface, const Vec3& point) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < state.layer_count(); ++l) {
    const InteractionMesh* mesh = state.mesh(static_cast<int>(l), surface);
    if (mesh == nullptr) continue;
    const Polygon leaf = mesh->node_polygon(mesh->find_leaf(0, point));
    for (std::size_t i = 0; i < leaf.size(); ++i) {
      const Vec3& a = leaf[i];
      const Vec3 along = (leaf[(i + 1) % leaf.size()] - a).normalized();
      nearest = std::min(nearest, std::abs(mesh->normal().cross(along).dot(point - a)));
    }
  }
  return nearest;
}

// L = (ρ E + M) / π at a point of a surface, with E summed over every layer's IM evaluated
// by the solver's own reconstruction (InteractionMesh::interpolate on the leaf holding it).
inline double solution_luminance_cd_m2(const ImState& state, int surface, const Vec3& point) {
  const ReceiverSurface& r = state.prepared().receivers()[static_cast<std::size_t>(surface)];
  double lux = 0.0;
  for (std::size_t l = 0; l < state.layer_count(); ++l) {
    const InteractionMesh* mesh = state.mesh(static_cast<int>(l), surface);
    if (mesh == nullptr) continue;
    double value = 0.0;
    mesh->interpolate(mesh->find_leaf(0, point), point, std::span<double>(&value, 1));
    lux += value;
  }
  return (r.reflectance[0] * lux + r.exitance_lm_m2[0]) / std::numbers::pi;
}

}  // namespace imrad::render_test
