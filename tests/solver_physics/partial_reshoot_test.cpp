// A layer that reflects re-shoots in part after a geometry change (reshoot_receivers): the
// patches it recomputes must be of the same shot as those it keeps, i.e. from what it sent at
// its latest shot and at the scale EnergyConservation gave its meshes; the shafts must flag
// every patch whose light the object can change. Gathering only the light the object cuts
// (reshoot_difference) must give what recomputing every patch gives.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "solver/dynamic/change_ops.hpp"
#include "solver/geometry/rotation.hpp"
#include "solver/shooting/partial_reshoot.hpp"
#include "solver/shooting/residues.hpp"
#include "tests/solver/test_scenes.hpp"

namespace imrad {
namespace {

// A grey box with a two-sided table top in layer "table", lit by one isotropic lamp.
Scene room_with_table() {
  Scene scene = testing::grey_scene();
  scene.materials = {Material{"wall", {0.5}, 0.0, false, 1.0},
                     Material{"wood", {0.4}, 0.0, false, 1.0}};
  testing::add_inward_box(scene, 4.0, 3.0, 2.8, false);  // layer "box"
  scene.layers.push_back(Layer{"table"});
  const int table = static_cast<int>(scene.layers.size() - 1);
  scene.surfaces.push_back(
      testing::make_surface(6, testing::rect_z(1.5, 1.0, 2.5, 2.0, 0.75, true), table, 1));
  scene.surfaces.push_back(
      testing::make_surface(7, testing::rect_z(1.5, 1.0, 2.5, 2.0, 0.749, false), table, 1));
  testing::add_isotropic(scene, Vec3(2.0, 1.5, 2.5), 300.0, "lamp");
  scene.solver.convergence = 2e-3;
  // The difference a change makes is gathered on the bintree alone: the light the object cuts
  // does not follow its shadow lines, so it is compared with recomputing every patch on the
  // same meshing (with discontinuity meshing the meshes differ by the table's sharp shadow).
  scene.solver.discontinuity_meshing = "off";
  return scene;
}

// Photometric flux of IM(l,R) for every layer and receiver, layer-major.
std::vector<double> mesh_fluxes(const ImState& state) {
  std::vector<double> out;
  const std::vector<double> ones(static_cast<std::size_t>(state.prepared().bands()), 1.0);
  for (std::size_t l = 0; l < state.layer_count(); ++l)
    for (const ReceiverSurface& r : state.prepared().receivers()) {
      const InteractionMesh* m = state.mesh(static_cast<int>(l), r.surface_id);
      out.push_back(m ? weighted_flux_lm(*m, ones, state.prepared().photopic_weights()) : 0.0);
    }
  return out;
}

void expect_same_fluxes(const std::vector<double>& a, const std::vector<double>& b,
                        double relative) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(a[i], b[i], relative * std::max(std::abs(b[i]), 1e-9)) << "layer×receiver " << i;
}

// apply_change of "remove table", the correction only (no propagation); `differential`:
// layers of luminaires and surfaces gather only the light the table cut (reshoot_difference),
// else they recompute the patches in a shaft (reshoot_receivers).
void correct_removal_of_the_table(ImState& state, bool differential = true) {
  ShootingOptions correct_only;
  correct_only.propagate_changes = false;
  correct_only.differential_reshoots = differential;
  Change remove;
  remove = RemoveLayer{"table"};
  apply_change(state, remove, correct_only);
}

TEST(PartialReshoot, RecomputedReceiversRepeatTheLayersLatestShot) {
  const Scene scene = room_with_table();
  ImState state(scene, scene.solver);
  solve(state, ShootingOptions{});
  const int box = scene.find_layer("box");
  // The walls' meshes were rescaled (by ~0.09% here): without their scale the recomputed
  // meshes would come out that much dark, 900 times the tolerance below; from the current
  // meshes instead of RM (other layers shot after the walls) they would differ too.
  ASSERT_GT(std::abs(state.layer(box).kernel_scale() - 1.0), 1e-4);
  const std::vector<double> before = mesh_fluxes(state);
  // Half the receivers recomputed whole, half kept (all recomputed, the balance after the
  // rebuild would restore a missing scale).
  std::vector<char> half(state.prepared().receivers().size(), 0);
  for (std::size_t i = 0; i < half.size(); i += 2) half[i] = 1;
  reshoot_receivers(state, box, half, [](std::size_t, const Polygon&) { return false; });
  // The same sample points, emission and scale: equal to rounding (vertex values are floats,
  // 6e-8 each; the balance factor after the rebuild is 1 up to it), against ~0.09% for a
  // missing scale.
  expect_same_fluxes(mesh_fluxes(state), before, 1e-6);
}

TEST(PartialReshoot, ShaftsFlagEveryPatchTheRemovedTableChanges) {
  const Scene scene = room_with_table();
  // By the shafts: the box re-shoots in part.
  ImState by_shafts(scene, scene.solver);
  solve(by_shafts, ShootingOptions{});
  const std::uint64_t evaluations_before = by_shafts.stats().illuminance_evaluations;
  correct_removal_of_the_table(by_shafts, false);
  const std::uint64_t shaft_evaluations =
      by_shafts.stats().illuminance_evaluations - evaluations_before;
  // Every patch of every layer that lit the table recomputed, from the same latest shots.
  ImState everywhere(scene, scene.solver);
  solve(everywhere, ShootingOptions{});
  const int table = scene.find_layer("table");
  std::vector<int> lit;
  for (std::size_t l = 0; l < everywhere.layer_count(); ++l)
    if (static_cast<int>(l) != table && everywhere.mesh(static_cast<int>(l), 6) != nullptr)
      lit.push_back(static_cast<int>(l));
  ASSERT_EQ(lit.size(), 2u);  // the lamp and the box
  everywhere.remove_layer(table);
  const std::uint64_t evaluations_removed = everywhere.stats().illuminance_evaluations;
  const std::vector<char> every(everywhere.prepared().receivers().size(), 1);
  for (int l : lit)
    reshoot_receivers(everywhere, l, every, [](std::size_t, const Polygon&) { return false; });
  const std::uint64_t all_evaluations =
      everywhere.stats().illuminance_evaluations - evaluations_removed;
  // A patch the shafts missed would keep the table's shadow in by_shafts.
  expect_same_fluxes(mesh_fluxes(by_shafts), mesh_fluxes(everywhere), 1e-6);
  // And the shafts spared work: the ceiling's patches see the box's walls past the table.
  EXPECT_LT(shaft_evaluations, all_evaluations);
}

TEST(PartialReshoot, AfterRemoveTheWallsMatchAWholeShotOfTheirLatestEmission) {
  const Scene scene = room_with_table();
  const int box = scene.find_layer("box");
  const int table = scene.find_layer("table");
  ImState in_part(scene, scene.solver);
  solve(in_part, ShootingOptions{});
  ASSERT_EQ(in_part.layer(box).last_threshold, scene.solver.relative_error);  // kept patches: final
  correct_removal_of_the_table(in_part);
  // The same state, the table removed, the walls' incoming light set back to RM (what they
  // had at their latest shot, the table's share included), then one whole shot of the walls.
  ImState whole(scene, scene.solver);
  solve(whole, ShootingOptions{});
  whole.remove_layer(table);
  for (int s : whole.sources(box).surfaces)
    for (std::size_t e = 0; e < whole.layer_count(); ++e) {
      const InteractionMesh* rm = whole.residual_mesh(static_cast<int>(e), s);
      whole.set_mesh(static_cast<int>(e), s, rm ? std::make_unique<InteractionMesh>(*rm) : nullptr);
    }
  shoot_layer(whole, box, scene.solver.relative_error);
  // Both are balanced to what was sent minus what escapes without the table; the kept patches
  // and the whole shot's differ by re-meshing only (2e-3 per receiver; the totals to 1e-4).
  // Without the balance the total comes out 0.15% low and the test fails: the walls' rescale
  // moves with the geometry. (Nearly every patch is recomputed here, so the balance alone
  // would restore a missing scale: RecomputedReceiversRepeatTheLayersLatestShot covers it.)
  const std::vector<double> ones{1.0};
  double total_in_part = 0.0, total_whole = 0.0;
  for (const ReceiverSurface& r : whole.prepared().receivers()) {
    if (!r.active()) continue;
    const double a = weighted_flux_lm(*in_part.mesh(box, r.surface_id), ones,
                                      in_part.prepared().photopic_weights());
    const double b =
        weighted_flux_lm(*whole.mesh(box, r.surface_id), ones, whole.prepared().photopic_weights());
    EXPECT_NEAR(a, b, 2e-3 * b) << "receiver " << r.surface_id;
    total_in_part += a;
    total_whole += b;
  }
  EXPECT_NEAR(total_in_part, total_whole, 1e-4 * total_whole);
}

// Every IM(l,·) of the layers that lit the table recomputed whole from their latest shots,
// after `edit` changed the geometry (as a whole re-shoot of the paper would, but without
// re-meshing noise from a new emission).
ImState recomputed_everywhere(const Scene& scene, const std::vector<int>& layers,
                              const std::function<void(ImState&)>& edit) {
  ImState state(scene, scene.solver);
  solve(state, ShootingOptions{});
  edit(state);
  const std::vector<char> every(state.prepared().receivers().size(), 1);
  for (int l : layers)
    reshoot_receivers(state, l, every, [](std::size_t, const Polygon&) { return false; });
  return state;
}

// Per layer × receiver, against recomputing every patch: ΔIM is refined to the accuracy a
// whole shot gives IM (1% of IM's mean per patch) and added to a mesh refined for the old
// light, so each mesh's flux differs by re-meshing within that threshold (measured up to
// 0.062% per receiver and 0.004% over a layer, remove and add); 0.2% per receiver, 0.02% over
// each layer. A gather that missed light through the object (the table's shadow left in) is
// off by 10–40% on the floor under it.
void expect_like_recomputed(const ImState& by_difference, const ImState& everywhere) {
  const std::vector<double> a = mesh_fluxes(by_difference), b = mesh_fluxes(everywhere);
  ASSERT_EQ(a.size(), b.size());
  const std::size_t receivers = everywhere.prepared().receivers().size();
  for (std::size_t l = 0; l < everywhere.layer_count(); ++l) {
    double total_a = 0.0, total_b = 0.0;
    for (std::size_t r = 0; r < receivers; ++r) {
      const std::size_t i = l * receivers + r;
      EXPECT_NEAR(a[i], b[i], 2e-3 * std::max(std::abs(b[i]), 1e-9))
          << "layer " << l << " receiver " << r;
      total_a += a[i];
      total_b += b[i];
    }
    EXPECT_NEAR(total_a, total_b, 2e-4 * std::max(std::abs(total_b), 1e-9)) << "layer " << l;
  }
}

TEST(PartialReshoot, TheLightTheRemovedTableCutMatchesRecomputingEveryPatch) {
  const Scene scene = room_with_table();
  const int table = scene.find_layer("table");
  ImState by_difference(scene, scene.solver);
  solve(by_difference, ShootingOptions{});
  const std::uint64_t rays_before = by_difference.stats().rays_cast;
  correct_removal_of_the_table(by_difference);
  const std::uint64_t difference_rays = by_difference.stats().rays_cast - rays_before;
  ImState by_shafts(scene, scene.solver);
  solve(by_shafts, ShootingOptions{});
  const std::uint64_t shaft_rays_before = by_shafts.stats().rays_cast;
  correct_removal_of_the_table(by_shafts, false);
  const std::uint64_t shaft_rays = by_shafts.stats().rays_cast - shaft_rays_before;
  const ImState everywhere =
      recomputed_everywhere(scene, {scene.find_layer("lamp"), scene.find_layer("box")},
                            [&](ImState& s) { s.remove_layer(table); });
  expect_like_recomputed(by_difference, everywhere);
  // Emitter nodes whose segments to a point cannot meet the table's boxes are skipped before
  // any ray (and of the rays asked for, the caster casts only those meeting the boxes).
  EXPECT_LT(difference_rays, shaft_rays / 2);
}

// The kernel of luminous surfaces splits where its rays disagree, so the difference is taken
// as two gathers (without and with the table), each split as a whole gather splits.
TEST(PartialReshoot, TheLightTheRemovedTableCutFromALuminousPanelMatchesRecomputingEveryPatch) {
  Scene scene = room_with_table();
  scene.luminaires.clear();
  scene.materials.push_back(Material{"panel", {0.0}, 2000.0, false, 1.0});
  scene.layers.push_back(Layer{"panel"});
  scene.surfaces.push_back(testing::make_surface(
      8, testing::rect_z(1.6, 1.2, 2.4, 1.8, 2.79, false),
      static_cast<int>(scene.layers.size() - 1), static_cast<int>(scene.materials.size() - 1)));
  const int table = scene.find_layer("table");
  ImState by_difference(scene, scene.solver);
  solve(by_difference, ShootingOptions{});
  correct_removal_of_the_table(by_difference);
  const ImState everywhere =
      recomputed_everywhere(scene, {scene.find_layer("panel"), scene.find_layer("box")},
                            [&](ImState& s) { s.remove_layer(table); });
  expect_like_recomputed(by_difference, everywhere);
}

TEST(PartialReshoot, TheLightAMovedTableCutsMatchesRecomputingEveryPatch) {
  const Scene scene = room_with_table();
  const int table = scene.find_layer("table");
  const Change move = MoveLayer{"table", Vec3(0.8, 0.4, 0.0), Vec3(0.0, 0.0, 30.0)};
  ImState by_difference(scene, scene.solver);
  solve(by_difference, ShootingOptions{});
  ShootingOptions correct_only;
  correct_only.propagate_changes = false;
  apply_change(by_difference, move, correct_only);
  // The same transform by hand: rotation about the origin, then the translation.
  const Eigen::Matrix3d rotation = rotation_xyz_deg(Vec3(0.0, 0.0, 30.0));
  const Vec3 translation(0.8, 0.4, 0.0);
  std::vector<InputSurface> moved = {scene.surfaces[6], scene.surfaces[7]};
  for (InputSurface& s : moved) {
    for (Vec3& v : s.vertices) v = rotation * v + translation;
    for (Polygon& piece : s.convex_pieces)
      for (Vec3& v : piece) v = rotation * v + translation;
    s.normal = (rotation * s.normal).normalized();
  }
  const ImState everywhere = recomputed_everywhere(
      scene, {scene.find_layer("lamp"), scene.find_layer("box")}, [&](ImState& s) {
        s.remove_layer(table);
        s.add_surfaces(moved, scene.layers, scene.materials);
      });
  expect_like_recomputed(by_difference, everywhere);
}

TEST(PartialReshoot, TheLightAnAddedTableCutsMatchesRecomputingEveryPatch) {
  const Scene with_table = room_with_table();
  Scene before = with_table;
  before.surfaces.resize(6);  // no table yet (its layer exists, empty)
  const AddSurfaces add{"",
                        {with_table.surfaces[6], with_table.surfaces[7]},
                        with_table.layers,
                        with_table.materials};
  ImState by_difference(before, before.solver);
  solve(by_difference, ShootingOptions{});
  ShootingOptions correct_only;
  correct_only.propagate_changes = false;
  apply_change(by_difference, add, correct_only);
  // The table's own meshes are built whole both ways; the room's lose the light it cuts.
  const ImState everywhere = recomputed_everywhere(
      before, {before.find_layer("lamp"), before.find_layer("box")},
      [&](ImState& s) { s.add_surfaces(add.surfaces, add.layer_table, add.material_table); });
  expect_like_recomputed(by_difference, everywhere);
}

}  // namespace
}  // namespace imrad
