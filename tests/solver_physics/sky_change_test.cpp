// Changes of sky and sun on a daylit room against from-scratch solves (issue 6: within 1% RMS),
// and the kept sky views (solver/kernels/sky_view_cache.hpp) against none: with them a new sky
// gives the same meshes without casting the portals' rays again, and a geometry change casts
// again the rays of the views it can alter.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/dynamic/change_ops.hpp"
#include "solver/results/results_builder.hpp"
#include "tests/solver/test_scenes.hpp"
#include "tests/solver_physics/probe_compare.hpp"

namespace imrad {
namespace {

Polygon south_wall(double x0, double x1, double z0, double z1) {  // y = 0, facing +y (inwards)
  return {Vec3(x0, 0, z0), Vec3(x0, 0, z1), Vec3(x1, 0, z1), Vec3(x1, 0, z0)};
}

// A 4 × 3 × 2.8 m room with a 2 × 1.3 m window in its south wall, a table, sky type 12 with
// the sun low in the south, so that the sun's patch falls on the floor and the table.
Scene daylit_room() {
  Scene scene = testing::grey_scene();
  scene.materials = {Material{"wall", {0.5}, 0.0, false, 1.0},
                     Material{"wood", {0.4}, 0.0, false, 1.0},
                     Material{"glass", {0.0}, 0.0, true, 0.8}};
  testing::add_inward_box(scene, 4.0, 3.0, 2.8, false);  // layer "box"; surface 2 is the south wall
  const int box = scene.surfaces[2].layer;
  scene.surfaces[2] = testing::make_surface(2, south_wall(0, 1, 0, 2.8), box, 0);
  for (const Polygon& p :
       {south_wall(3, 4, 0, 2.8), south_wall(1, 3, 0, 0.9), south_wall(1, 3, 2.2, 2.8)})
    scene.surfaces.push_back(
        testing::make_surface(static_cast<int>(scene.surfaces.size()), p, box, 0));
  scene.layers.push_back(Layer{"window"});
  scene.surfaces.push_back(testing::make_surface(static_cast<int>(scene.surfaces.size()),
                                                 south_wall(1, 3, 0.9, 2.2),
                                                 static_cast<int>(scene.layers.size() - 1), 2));
  scene.layers.push_back(Layer{"table"});
  const int table = static_cast<int>(scene.layers.size() - 1);
  for (bool up : {true, false})
    scene.surfaces.push_back(testing::make_surface(
        static_cast<int>(scene.surfaces.size()),
        testing::rect_z(1.5, 1.0, 2.5, 2.0, up ? 0.75 : 0.749, up), table, 1));
  SkySpec sky;
  sky.type = 12;
  sky.diffuse_horizontal_lux = 10000.0;
  sky.sun = SunSpec{};
  sky.sun->altitude_deg = 30.0;
  sky.sun->azimuth_deg = 180.0;
  sky.sun->direct_normal_lux = 40000.0;
  scene.sky = sky;
  scene.layers.push_back(Layer{"sky"});  // layers of their own, as the scene loader adds them
  scene.layers.push_back(Layer{"sun"});
  scene.solver.convergence = 2e-3;
  return scene;
}

std::vector<ProbePoint> probes() {
  std::vector<ProbePoint> p;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 6; ++j) {
      const double x = 0.25 + 3.5 * i / 7.0, y = 0.25 + 2.5 * j / 5.0;
      p.push_back({Vec3(x, y, 0.001), Vec3::UnitZ()});               // floor
      p.push_back({Vec3(x, 2.999, 0.2 + 0.4 * j), -Vec3::UnitY()});  // north wall
      p.push_back({Vec3(x, y, 2.799), -Vec3::UnitZ()});              // ceiling
    }
  return p;
}

using testing::rms_relative;

Change sun_change(double altitude_deg, double azimuth_deg) {
  SunSpec sun = *daylit_room().sky->sun;
  sun.altitude_deg = altitude_deg;
  sun.azimuth_deg = azimuth_deg;
  return SetSun{sun};
}

// The table raised and slid towards the window: it shadows other points' view of the sky.
Change table_move() {
  return MoveLayer{"table", Vec3(0.0, -0.6, 0.3), Vec3(0.0, 0.0, 0.0)};
}

int sky_layer(const ImState& state) {
  for (std::size_t l = 0; l < state.layer_count(); ++l)
    if (state.sources(static_cast<int>(l)).natural == NaturalPart::sky) return static_cast<int>(l);
  return -1;
}

// The largest difference between two states' IM(sky,R), relative to the largest value.
double sky_mesh_difference(const ImState& a, const ImState& b) {
  const int l = sky_layer(a);
  double worst = 0.0, largest = 0.0;
  for (const ReceiverSurface& r : a.prepared().receivers()) {
    const InteractionMesh* x = a.mesh(l, r.surface_id);
    const InteractionMesh* y = b.mesh(l, r.surface_id);
    if ((x == nullptr) != (y == nullptr)) return 1.0;
    if (x == nullptr) continue;
    if (x->values().size() != y->values().size()) return 1.0;
    for (std::size_t i = 0; i < x->values().size(); ++i) {
      worst = std::max(worst, std::abs(static_cast<double>(x->values()[i]) -
                                       static_cast<double>(y->values()[i])));
      largest = std::max(largest, std::abs(static_cast<double>(y->values()[i])));
    }
  }
  return largest > 0.0 ? worst / largest : 0.0;
}

void expect_matches_scratch(const Change& change, Scene after) {
  ImState state(daylit_room(), daylit_room().solver);
  solve(state, ShootingOptions{});
  apply_change(state, change, ShootingOptions{});
  after.solver = daylit_room().solver;
  ImState scratch(after, after.solver);
  solve(scratch, ShootingOptions{});
  const double rms = rms_relative(probe(state, probes()), probe(scratch, probes()));
  std::cout << "[ measured ] " << op_name(change.op) << ": RMS " << 100.0 * rms
            << "% from scratch\n";
  EXPECT_LT(rms, 0.01) << op_name(change.op);
}

TEST(SkyChanges, SetSunMatchesScratch) {
  Scene after = daylit_room();
  after.sky->sun->altitude_deg = 12.0;
  after.sky->sun->azimuth_deg = 150.0;
  expect_matches_scratch(sun_change(12.0, 150.0), after);
}

TEST(SkyChanges, SetSkyMatchesScratch) {
  Scene after = daylit_room();
  after.sky->type = 3;
  after.sky->diffuse_horizontal_lux = 7000.0;
  after.sky->sun.reset();
  expect_matches_scratch(SetSky{*after.sky}, after);
}

// Two states, solved alike, one keeping sky views and one not, changed alike.
struct Pair {
  ImState kept{daylit_room(), daylit_room().solver};
  ImState none{daylit_room(), daylit_room().solver};
  Pair() {
    none.set_keep_sky_views(false);
    solve(kept, ShootingOptions{});
    solve(none, ShootingOptions{});
  }
};

TEST(SkyChanges, KeptSkyViewsGiveTheSameSkyWithoutThePortalsRays) {
  Pair p;
  ASSERT_NE(p.kept.sky_views(), nullptr);
  EXPECT_GT(p.kept.sky_views()->view_count(), 100u);
  ShootingOptions correct_only;
  correct_only.propagate_changes = false;
  const std::uint64_t kept_before = p.kept.stats().rays_cast,
                      none_before = p.none.stats().rays_cast;
  apply_change(p.kept, sun_change(12.0, 150.0), correct_only);
  apply_change(p.none, sun_change(12.0, 150.0), correct_only);
  // The same values from the same pieces (the view is geometry only): the same meshes.
  EXPECT_LT(sky_mesh_difference(p.kept, p.none), 1e-12);
  const double kept_rays = static_cast<double>(p.kept.stats().rays_cast - kept_before);
  const double none_rays = static_cast<double>(p.none.stats().rays_cast - none_before);
  std::cout << "[ measured ] set_sun correction: " << kept_rays << " rays with sky views, "
            << none_rays << " without\n";
  // What is left is the sun's rays and the sky's points the new sky refines anew.
  EXPECT_LT(kept_rays, 0.25 * none_rays);
}

TEST(SkyChanges, AGeometryChangeRetracesTheSkyViewsItCanAlter) {
  Pair p;
  const SkyViewCache& views = *p.kept.sky_views();
  struct Seen {
    int surface;
    SkyViewCache::Key key;
    std::vector<SkyViewPiece> pieces;
  };
  std::vector<Seen> before;
  for (int s : views.surfaces())
    for (const auto& [key, pieces] : *views.views(s)) before.push_back({s, key, pieces});
  for (ImState* s : {&p.kept, &p.none}) apply_change(*s, table_move(), ShootingOptions{});
  std::size_t kept = 0, of_live_surfaces = 0, retraced = 0;
  for (const Seen& b : before) {
    of_live_surfaces +=
        p.kept.prepared().receivers()[static_cast<std::size_t>(b.surface)].removed ? 0 : 1;
    const auto* v = views.views(b.surface);
    const auto it = v != nullptr ? v->find(b.key) : SkyViewCache::Views::const_iterator{};
    if (v == nullptr || it == v->end()) continue;
    ++kept;
    bool same = it->second.size() == b.pieces.size();
    for (std::size_t i = 0; same && i < b.pieces.size(); ++i)
      same = it->second[i].code == b.pieces[i].code;
    retraced += same ? 0 : 1;
  }
  std::cout << "[ measured ] the move kept " << kept << " of " << before.size() << " sky views, "
            << retraced << " of them with rays the table now blocks or frees\n";
  // The views of the table's old surfaces go; every other is kept, and those the table's
  // shadow moved over have other rays blocked.
  EXPECT_EQ(kept, of_live_surfaces);
  EXPECT_LT(of_live_surfaces, before.size());
  EXPECT_GT(retraced, 0u);
  EXPECT_LT(retraced, kept / 2);
  ShootingOptions correct_only;
  correct_only.propagate_changes = false;
  for (ImState* s : {&p.kept, &p.none}) apply_change(*s, sun_change(12.0, 150.0), correct_only);
  // A view the move altered, kept without its rays cast again, would differ here from a fresh
  // evaluation.
  EXPECT_LT(sky_mesh_difference(p.kept, p.none), 1e-12);
}

TEST(SkyChanges, ViewsAreNotKeptThroughAGeometryChangeWhileTheSkyIsDark) {
  // A sky of no diffuse light has no sky layer, so no shafts: a move then drops every view,
  // and the sky brought back afterwards is evaluated afresh.
  Pair p;
  SkySpec dark_sky = *daylit_room().sky;
  dark_sky.diffuse_horizontal_lux = 0.0;
  const Change dark = SetSky{dark_sky}, back = SetSky{*daylit_room().sky};
  ShootingOptions correct_only;
  correct_only.propagate_changes = false;
  for (ImState* s : {&p.kept, &p.none}) {
    apply_change(*s, dark, correct_only);
    apply_change(*s, table_move(), correct_only);
    apply_change(*s, back, correct_only);
  }
  EXPECT_LT(sky_mesh_difference(p.kept, p.none), 1e-12);
}

}  // namespace
}  // namespace imrad
