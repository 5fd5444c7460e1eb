// stats.json's energy terms (SPEC.md §4): every term ≥ 0, `escaped` measured by rays (exactly
// 0 in a closed room), and emitted = absorbed + escaped + unshot up to the kernels'
// integration error, which `balance_error` reports. Against closed forms: an isotropic lamp
// of I cd at height h above the centre of an L × L floor sends I Ω onto it, with
// Ω = 4 asin(L² / (L² + 4h²)), and the rest to the sky; what the floor reflects all escapes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

void expect_non_negative_terms(const std::map<std::string, double>& e) {
  for (const char* term : {"emitted", "absorbed", "escaped", "unshot", "sent", "received"})
    EXPECT_GE(e.at(term), 0.0) << term;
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
  expect_non_negative_terms(e);
  const double emitted = 4.0 * std::numbers::pi * kCandela;
  const double onto_floor = kCandela * floor_solid_angle();
  EXPECT_NEAR(e.at("emitted"), emitted, 1e-9 * emitted);
  EXPECT_NEAR(e.at("escaped"), emitted - onto_floor, 0.002 * emitted);
  EXPECT_NEAR(e.at("absorbed"), onto_floor, 0.01 * onto_floor);
  EXPECT_LT(std::abs(e.at("balance_error")), 0.01 * emitted);
}

TEST(EnergyAccounting, WhatAFloorReflectsEscapesToo) {
  constexpr double kRho = 0.5;
  const auto e = solved_energy(floor_under_lamp(kRho));
  expect_non_negative_terms(e);
  const double emitted = 4.0 * std::numbers::pi * kCandela;
  const double onto_floor = kCandela * floor_solid_angle();
  EXPECT_NEAR(e.at("absorbed"), (1 - kRho) * onto_floor, 0.01 * onto_floor);
  EXPECT_NEAR(e.at("escaped"), emitted - onto_floor + kRho * onto_floor, 0.01 * emitted);
  EXPECT_LT(std::abs(e.at("balance_error")), 0.01 * emitted);
}

// A closed room: no ray escapes, so `escaped` is exactly 0 and never negative; the balance
// closes to the kernels' integration error (measured 0.4% in office_downlights).
TEST(EnergyAccounting, NothingEscapesAClosedRoom) {
  Scene scene = testing::grey_scene();
  scene.materials = {Material{"grey", {0.5}, 0.0, false, 1.0}};
  testing::add_inward_box(scene, 4.0, 3.0, 2.5, true);
  testing::add_isotropic(scene, Vec3(1.2, 1.0, 2.2), 500.0, "lamp");
  const auto e = solved_energy(scene);
  expect_non_negative_terms(e);
  EXPECT_EQ(e.at("escaped"), 0.0);
  EXPECT_LT(std::abs(e.at("balance_error")), 0.01 * e.at("emitted"));
  EXPECT_LT(e.at("absorbed"), 1.01 * e.at("emitted"));
}

}  // namespace
}  // namespace imrad
