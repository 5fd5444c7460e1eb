// imrad view --live without a window: the LiveSession applies changes in its worker, and what
// it hands back equals build_result of a state changed directly; requests coalesce.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/scene/scene_loader.hpp"
#include "solver/dynamic/change_ops.hpp"
#include "solver/results/results_builder.hpp"
#include "tests/viz/render_scene.hpp"
#include "viz/base/live_session.hpp"

namespace imrad {
namespace {

int find_control(const LiveSession& session, LiveControlKind kind, const std::string& layer) {
  const std::vector<LiveControl>& controls = session.controls();
  for (std::size_t i = 0; i < controls.size(); ++i)
    if (controls[i].kind == kind && controls[i].layer == layer) return static_cast<int>(i);
  return -1;
}

std::unique_ptr<LiveSession> solved_session() {
  render_test::SolvedScene solved = render_test::solve_box_with_table();
  return std::make_unique<LiveSession>(std::move(solved.state), ShootingOptions{});
}

// A fresh solve of the same scene with `changes` applied directly, as `imrad solve` does.
MultiBlockResult changed_directly(const std::vector<Change>& changes) {
  render_test::SolvedScene solved = render_test::solve_box_with_table();
  for (const Change& change : changes) apply_change(*solved.state, change, ShootingOptions{});
  return build_result(*solved.state);
}

void expect_equal(const std::vector<double>& a, const std::vector<double>& b,
                  const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double tolerance = 1e-12 * std::max(1.0, std::abs(b[i]));
    ASSERT_NEAR(a[i], b[i], tolerance) << what << " [" << i << "]";
  }
}

void expect_same_result(const MultiBlockResult& live, const MultiBlockResult& direct) {
  ASSERT_EQ(live.blocks.size(), direct.blocks.size());
  for (std::size_t b = 0; b < live.blocks.size(); ++b) {
    const PolygonMeshBlock& x = live.blocks[b];
    const PolygonMeshBlock& y = direct.blocks[b];
    ASSERT_EQ(x.name, y.name);
    ASSERT_EQ(x.points.size(), y.points.size()) << x.name;
    for (std::size_t p = 0; p < x.points.size(); ++p) ASSERT_EQ(x.points[p], y.points[p]) << x.name;
    ASSERT_EQ(x.cell_offsets, y.cell_offsets) << x.name;
    ASSERT_EQ(x.connectivity, y.connectivity) << x.name;
    ASSERT_EQ(x.point_arrays.size(), y.point_arrays.size()) << x.name;
    for (std::size_t a = 0; a < x.point_arrays.size(); ++a) {
      ASSERT_EQ(x.point_arrays[a].name, y.point_arrays[a].name);
      expect_equal(x.point_arrays[a].values, y.point_arrays[a].values,
                   x.name + "." + x.point_arrays[a].name);
    }
    ASSERT_EQ(x.cell_arrays.size(), y.cell_arrays.size()) << x.name;
    for (std::size_t a = 0; a < x.cell_arrays.size(); ++a) {
      expect_equal(x.cell_arrays[a].values, y.cell_arrays[a].values,
                   x.name + "." + x.cell_arrays[a].name);
    }
  }
}

TEST(LiveSession, OffersTheSceneControls) {
  const auto session = solved_session();
  EXPECT_GE(find_control(*session, LiveControlKind::reflectance, "box"), 0);
  EXPECT_GE(find_control(*session, LiveControlKind::reflectance, "table"), 0);
  EXPECT_GE(find_control(*session, LiveControlKind::visible, "table"), 0);
  EXPECT_GE(find_control(*session, LiveControlKind::dimming, "lamp"), 0);
  EXPECT_EQ(find_control(*session, LiveControlKind::reflectance, "lamp"), -1);
  EXPECT_EQ(find_control(*session, LiveControlKind::sun_altitude, ""), -1);  // no sky
  const int box = find_control(*session, LiveControlKind::reflectance, "box");
  EXPECT_DOUBLE_EQ(session->controls()[static_cast<std::size_t>(box)].initial, 0.5);
  std::uint64_t generation = 0;
  ASSERT_TRUE(session->take_result(generation).has_value());
  EXPECT_EQ(generation, 1u);
  EXPECT_FALSE(session->take_result(generation).has_value());  // nothing newer
}

TEST(LiveSession, ReflectanceChangeInTheWorkerEqualsTheDirectChange) {
  const auto session = solved_session();
  std::uint64_t generation = 0;
  const std::optional<MultiBlockResult> before = session->take_result(generation);
  ASSERT_TRUE(before.has_value());
  const int box = find_control(*session, LiveControlKind::reflectance, "box");
  EXPECT_DOUBLE_EQ(session->request(box, 0.3), 0.3);
  ASSERT_TRUE(session->wait_idle(300.0));
  const std::optional<MultiBlockResult> live = session->take_result(generation);
  ASSERT_TRUE(live.has_value());
  EXPECT_EQ(generation, 2u);
  const std::vector<LiveApplied> log = session->applied();
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0].error, "");
  EXPECT_NE(session->progress_text().find("done"), std::string::npos) << session->progress_text();
  expect_same_result(*live, changed_directly({SetReflectance{"box", {0.3}}}));
}

TEST(LiveSession, DimmingThenHidingAndShowingALayerEqualTheDirectChanges) {
  const auto session = solved_session();
  const int lamp = find_control(*session, LiveControlKind::dimming, "lamp");
  const int table = find_control(*session, LiveControlKind::visible, "table");
  const int table_rho = find_control(*session, LiveControlKind::reflectance, "table");
  session->request(lamp, 0.5);
  ASSERT_TRUE(session->wait_idle(300.0));
  session->request(table_rho, 0.7);
  ASSERT_TRUE(session->wait_idle(300.0));
  session->request(table, 0.0);  // hide
  ASSERT_TRUE(session->wait_idle(300.0));
  std::uint64_t generation = 0;
  std::optional<MultiBlockResult> hidden = session->take_result(generation);
  ASSERT_TRUE(hidden.has_value());
  EXPECT_EQ(generation, 4u);

  // The direct sequence, written out by hand: add = the table's surfaces of the scene.
  const Scene scene = render_test::box_with_table_scene();
  AddSurfaces add{"table", {}, scene.layers, scene.materials};
  for (const InputSurface& s : scene.surfaces)
    if (s.layer == scene.find_layer("table")) add.surfaces.push_back(s);
  std::vector<Change> direct = {ScaleFlux{"lamp", "", 0.5}, SetReflectance{"table", {0.7}},
                                RemoveLayer{"table"}};
  expect_same_result(*hidden, changed_directly(direct));

  session->request(table, 1.0);  // show again: its surfaces back, with the reflectance set live
  ASSERT_TRUE(session->wait_idle(300.0));
  const std::optional<MultiBlockResult> shown = session->take_result(generation);
  ASSERT_TRUE(shown.has_value());
  const std::vector<LiveApplied> log = session->applied();
  ASSERT_EQ(log.size(), 4u);
  for (const LiveApplied& entry : log) EXPECT_EQ(entry.error, "");
  ASSERT_EQ(log[3].changes.size(), 2u);  // add, then set_reflectance 0.7 again
  EXPECT_EQ(op_name(log[3].changes[1].op), "set_reflectance");
  direct.emplace_back(add);
  direct.emplace_back(SetReflectance{"table", {0.7}});
  expect_same_result(*shown, changed_directly(direct));
}

TEST(LiveSession, RequestsCoalesceToTheLatestValue) {
  const auto session = solved_session();
  const int box = find_control(*session, LiveControlKind::reflectance, "box");
  const int lamp = find_control(*session, LiveControlKind::dimming, "lamp");
  session->set_hold(true);
  session->request(box, 0.3);
  session->request(box, 0.35);
  session->request(lamp, 0.8);
  session->request(box, 0.4);
  session->request(lamp, 0.6);
  EXPECT_TRUE(session->busy());
  EXPECT_FALSE(session->wait_idle(0.2));  // held: queued, not started
  EXPECT_TRUE(session->applied().empty());
  session->set_hold(false);
  ASSERT_TRUE(session->wait_idle(300.0));
  const std::vector<LiveApplied> log = session->applied();
  ASSERT_EQ(log.size(), 2u);  // one change per control, each with its latest value
  for (const LiveApplied& entry : log) {
    EXPECT_EQ(entry.error, "");
    if (entry.control == box) {
      EXPECT_DOUBLE_EQ(entry.value, 0.4);
    } else {
      EXPECT_EQ(entry.control, lamp);
      EXPECT_DOUBLE_EQ(entry.value, 0.6);
      ASSERT_EQ(entry.changes.size(), 1u);
      EXPECT_DOUBLE_EQ(std::get<ScaleFlux>(entry.changes[0].op).factor, 0.6);  // from 1.0
    }
  }

  // While a change runs, later values replace each other: 0.2 may start, 0.25 never runs.
  session->request(box, 0.2);
  session->request(box, 0.25);
  session->request(box, 0.15);
  ASSERT_TRUE(session->wait_idle(300.0));
  const std::vector<LiveApplied> more = session->applied();
  ASSERT_GE(more.size(), 3u);
  ASSERT_LE(more.size(), 4u);
  for (std::size_t i = 2; i < more.size(); ++i) EXPECT_NE(more[i].value, 0.25);
  EXPECT_DOUBLE_EQ(more.back().value, 0.15);
  EXPECT_DOUBLE_EQ(session->value(box), 0.15);
}

TEST(LiveSession, SunAltitudeChangeEqualsTheDirectSetSun) {
  const Scene scene =
      load_scene(std::filesystem::path(IMRAD_SOURCE_DIR) / "data/scenes/daylit_office.json");
  const auto solved = [&] {
    auto state = std::make_unique<ImState>(scene, scene.solver);
    solve(*state, ShootingOptions{});
    return state;
  };
  LiveSession session(solved(), ShootingOptions{});
  const int altitude = find_control(session, LiveControlKind::sun_altitude, "");
  const int azimuth = find_control(session, LiveControlKind::sun_azimuth, "");
  ASSERT_GE(altitude, 0);
  ASSERT_GE(azimuth, 0);
  EXPECT_DOUBLE_EQ(session.controls()[static_cast<std::size_t>(altitude)].initial, 10.0);
  EXPECT_DOUBLE_EQ(session.controls()[static_cast<std::size_t>(azimuth)].initial, 170.0);
  session.request(altitude, 30.0);
  ASSERT_TRUE(session.wait_idle(600.0));
  std::uint64_t generation = 0;
  const std::optional<MultiBlockResult> live = session.take_result(generation);
  ASSERT_TRUE(live.has_value());
  ASSERT_EQ(session.applied().size(), 1u);
  EXPECT_EQ(session.applied()[0].error, "");

  const std::unique_ptr<ImState> direct = solved();
  SunSpec sun = *scene.sky->sun;
  sun.altitude_deg = 30.0;
  apply_change(*direct, SetSun{sun}, ShootingOptions{});
  expect_same_result(*live, build_result(*direct));
}

TEST(LiveSession, ClampsAndReportsWhatItCannotApply) {
  const auto session = solved_session();
  const int box = find_control(*session, LiveControlKind::reflectance, "box");
  const int table = find_control(*session, LiveControlKind::visible, "table");
  EXPECT_DOUBLE_EQ(session->request(box, 3.0), 0.95);
  EXPECT_DOUBLE_EQ(session->request(table, 0.3), 0.0);
  EXPECT_DOUBLE_EQ(session->request(table, 0.0), 0.0);  // already wanted: nothing queued
  ASSERT_TRUE(session->wait_idle(300.0));
  EXPECT_EQ(session->applied().size(), 2u);
}

}  // namespace
}  // namespace imrad
