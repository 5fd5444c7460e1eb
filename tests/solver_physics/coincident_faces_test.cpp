// Faces drawn over each other in one plane (SPEC.md §2): a floor doubled as CAD exports do and
// a rug drawn on the floor with the floor's own reflectance must light the room as the floor
// alone does. Before the covered part was hidden, both faces received and reflected the same
// light, and the walls came out brighter by the floor's share of their light (several %).
#include <gtest/gtest.h>

#include "solver/dynamic/change_ops.hpp"
#include "solver/results/results_builder.hpp"
#include "solver/shooting/shooting.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

constexpr double kW = 4.0, kD = 3.0, kH = 2.5;

Scene room() {
  Scene scene = testing::grey_scene();
  scene.materials = {Material{"grey", {0.5}, 0.0, false, 1.0}};
  testing::add_inward_box(scene, kW, kD, kH, true);
  testing::add_isotropic(scene, Vec3(1.2, 1.0, 2.2), 500.0, "lamp");
  scene.solver.relative_error = 0.01;
  scene.solver.convergence = 1e-4;
  return scene;
}

void add_floor_face(Scene& scene, const Polygon& polygon, const std::string& layer) {
  scene.layers.push_back(Layer{layer});
  scene.surfaces.push_back(testing::make_surface(static_cast<int>(scene.surfaces.size()), polygon,
                                                 static_cast<int>(scene.layers.size() - 1), 0));
}

// Points on the walls and the ceiling, 5 mm in front of them, facing into the room.
std::vector<ProbePoint> room_probes() {
  std::vector<ProbePoint> p;
  for (double z : {0.5, 1.2, 2.0}) {
    p.push_back({Vec3(0.005, 1.5, z), Vec3::UnitX()});
    p.push_back({Vec3(kW - 0.005, 1.0, z), -Vec3::UnitX()});
    p.push_back({Vec3(2.5, 0.005, z), Vec3::UnitY()});
    p.push_back({Vec3(1.0, kD - 0.005, z), -Vec3::UnitY()});
  }
  p.push_back({Vec3(3.0, 2.0, kH - 0.005), -Vec3::UnitZ()});
  p.push_back({Vec3(1.0, 1.0, kH - 0.005), -Vec3::UnitZ()});
  return p;
}

// The reflected light alone (total minus the lamp's direct light), which a doubled floor
// would change.
std::vector<double> reflected_lux(const ImState& state) {
  const ProbeResult r = probe(state, room_probes());
  std::size_t lamp = 0;
  while (r.layer_names[lamp] != "lamp") ++lamp;
  std::vector<double> out;
  for (std::size_t i = 0; i < r.lux.size(); ++i) out.push_back(r.total_lux[i] - r.lux[i][lamp]);
  return out;
}

std::vector<double> reflected_lux(const Scene& scene, std::vector<CoveredFace>* covered) {
  ImState state(scene, scene.solver);
  solve(state, ShootingOptions{});
  if (covered) *covered = state.prepared().covered_faces();
  return reflected_lux(state);
}

// Relative differences within 1% (the acceptance), where the solve's own noise between two
// scenes of different meshes is ~0.3% (refinement 1%, converged to 1e-4).
void expect_same_light(const std::vector<double>& got, const std::vector<double>& plain) {
  ASSERT_EQ(got.size(), plain.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_NEAR(got[i] / plain[i], 1.0, 0.01)
        << "probe " << i << ": " << got[i] << " against " << plain[i];
}

// The room without the extra face, solved once for both tests.
const std::vector<double>& plain_room() {
  static const std::vector<double> plain = reflected_lux(room(), nullptr);
  return plain;
}

TEST(CoincidentFaces, ADoubledFloorLightsTheRoomAsOneFloor) {
  const std::vector<double>& plain = plain_room();
  Scene doubled = room();
  add_floor_face(doubled, doubled.surfaces[0].vertices, "floor_copy");
  std::vector<CoveredFace> covered;
  const std::vector<double> got = reflected_lux(doubled, &covered);
  // The two are the same size: the one drawn later covers.
  ASSERT_EQ(covered.size(), 1u);
  EXPECT_EQ(covered[0].covered, 0);
  EXPECT_EQ(covered[0].covering, static_cast<int>(doubled.surfaces.size() - 1));
  EXPECT_NEAR(covered[0].overlap_m2, kW * kD, 1e-9);
  expect_same_light(got, plain);
}

TEST(CoincidentFaces, ARugOnTheFloorCoversItsPart) {
  const std::vector<double>& plain = plain_room();
  Scene with_rug = room();
  add_floor_face(with_rug, testing::rect_z(0.8, 0.6, 2.6, 1.9, 0.0, true), "rug");
  std::vector<CoveredFace> covered;
  const std::vector<double> got = reflected_lux(with_rug, &covered);
  ASSERT_EQ(covered.size(), 1u);
  EXPECT_EQ(covered[0].covered, 0);  // the floor, the larger
  EXPECT_NEAR(covered[0].overlap_m2, 1.8 * 1.3, 1e-9);
  expect_same_light(got, plain);
}

// A rug added by a change covers the floor as one in the scene does, and taken away again
// uncovers it: each equals a from-scratch solve.
TEST(CoincidentFaces, ARugAddedOrRemovedByAChangeMatchesScratch) {
  const Scene plain = room();
  Scene with_rug = room();
  add_floor_face(with_rug, testing::rect_z(0.8, 0.6, 2.6, 1.9, 0.0, true), "rug");
  ImState state(plain, plain.solver);
  solve(state, ShootingOptions{});
  Change add;
  add = AddSurfaces{"rug", {with_rug.surfaces.back()}, with_rug.layers, with_rug.materials};
  apply_change(state, add, ShootingOptions{});
  ASSERT_EQ(state.prepared().covered_faces().size(), 1u);
  expect_same_light(reflected_lux(state), reflected_lux(with_rug, nullptr));
  Change remove;
  remove = RemoveLayer{"rug"};
  apply_change(state, remove, ShootingOptions{});
  EXPECT_TRUE(state.prepared().covered_faces().empty());
  EXPECT_TRUE(state.prepared().receivers()[0].covered_by.empty());
  expect_same_light(reflected_lux(state), plain_room());
}

}  // namespace
}  // namespace imrad
