// stats.json's energy terms (SPEC.md §4, solver/shooting/energy_ledger.hpp): every term ≥ 0,
// `escaped` measured by rays (exactly 0 in a closed room), and emitted = absorbed + escaped +
// unshot − overshot to rounding (1e-9 relative), before and after changes; the meshes'
// integration error is reported apart (`integration_error_max_percent`). Against closed forms: an
// isotropic lamp of I cd at height h above the centre of an L × L floor sends I Ω onto it, with Ω =
// 4 asin(L² / (L² + 4h²)), and the rest to the sky; what the floor reflects all escapes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/dynamic/change_ops.hpp"
#include "solver/shooting/shooting.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

constexpr double kCandela = 100.0, kSide = 4.0, kHeight = 1.0;

Scene floor_under_lamp(double rho) {
  Scene scene = testing::grey_scene();
  scene.materials = {Material{"floor", {rho}, 0.0, false, 1.0}};
  scene.layers.push_back(Layer{"floor"});
  const double h = kSide / 2;
  scene.surfaces.push_back(
      testing::make_surface(0, testing::rect_z(-h, -h, h, h, 0.0, true), 0, 0));
  testing::add_isotropic(scene, Vec3(0, 0, kHeight), kCandela, "lamp");
  return scene;
}

std::map<std::string, double> solved_energy(const Scene& scene) {
  ImState state(scene, scene.solver);
  solve(state, ShootingOptions{});
  return state.stats().energy_lm;
}

// Every term ≥ 0, and the balance closed to rounding.
void expect_honest_terms(const std::map<std::string, double>& e) {
  for (const char* term : {"emitted", "absorbed", "escaped", "unshot", "overshot", "residue",
                           "integration_error_max_percent"})
    EXPECT_GE(e.at(term), 0.0) << term;
  EXPECT_LT(std::abs(e.at("balance_error")), 1e-9 * e.at("emitted"));
}

double floor_solid_angle() {
  const double l2 = kSide * kSide;
  return 4.0 * std::asin(l2 / (l2 + 4.0 * kHeight * kHeight));
}

// 128² directions of equal solid angle against a sharp-edged floor: the escaped share to
// ~0.2% of the flux (the cells the floor's edge cuts); the floor's meshes integrate its
// illuminance to the refinement threshold (1%).
TEST(EnergyAccounting, WhatMissesABlackFloorEscapes) {
  const auto e = solved_energy(floor_under_lamp(0.0));
  expect_honest_terms(e);
  const double emitted = 4.0 * std::numbers::pi * kCandela;
  const double onto_floor = kCandela * floor_solid_angle();
  EXPECT_NEAR(e.at("emitted"), emitted, 1e-9 * emitted);
  EXPECT_NEAR(e.at("escaped"), emitted - onto_floor, 0.002 * emitted);
  EXPECT_NEAR(e.at("absorbed"), onto_floor, 0.003 * onto_floor);
}

TEST(EnergyAccounting, WhatAFloorReflectsEscapesToo) {
  constexpr double kRho = 0.5;
  const auto e = solved_energy(floor_under_lamp(kRho));
  expect_honest_terms(e);
  const double emitted = 4.0 * std::numbers::pi * kCandela;
  const double onto_floor = kCandela * floor_solid_angle();
  EXPECT_NEAR(e.at("absorbed"), (1 - kRho) * onto_floor, 0.01 * onto_floor);
  EXPECT_NEAR(e.at("escaped"), emitted - onto_floor + kRho * onto_floor, 0.003 * emitted);
}

// A closed room: no ray escapes, so `escaped` is exactly 0; what was emitted is absorbed or
// still to be shot. Then a table taken away and put back (light taken back from where its
// shadow was, and given again): the balance stays closed after each change.
TEST(EnergyAccounting, NothingEscapesAClosedRoomBeforeOrAfterChanges) {
  Scene scene = testing::grey_scene();
  scene.materials = {Material{"grey", {0.5}, 0.0, false, 1.0}};
  testing::add_inward_box(scene, 4.0, 3.0, 2.5, true);
  testing::add_isotropic(scene, Vec3(1.2, 1.0, 2.2), 500.0, "lamp");
  scene.layers.push_back(Layer{"table"});
  scene.surfaces.push_back(testing::make_surface(static_cast<int>(scene.surfaces.size()),
                                                 testing::rect_z(0.8, 0.5, 2.0, 1.5, 0.75, true),
                                                 static_cast<int>(scene.layers.size() - 1), 0));
  ImState state(scene, scene.solver);
  solve(state, ShootingOptions{});
  auto e = state.stats().energy_lm;
  expect_honest_terms(e);
  EXPECT_EQ(e.at("escaped"), 0.0);
  EXPECT_LE(e.at("absorbed") + e.at("unshot"), e.at("emitted") * (1 + 1e-9));
  Change remove;
  remove = RemoveLayer{"table"};
  apply_change(state, remove, ShootingOptions{});
  expect_honest_terms(state.stats().energy_lm);
  EXPECT_EQ(state.stats().energy_lm.at("escaped"), 0.0);
  Change add;
  add = AddSurfaces{"table", {scene.surfaces.back()}, scene.layers, scene.materials};
  apply_change(state, add, ShootingOptions{});
  expect_honest_terms(state.stats().energy_lm);
}

}  // namespace
}  // namespace imrad
