// Bad luminaires, sky, grids, solver settings and changes: every error is one line naming the
// file, the JSON path and what is expected.
#include <gtest/gtest.h>

#include "tests/io/scene/scene_test_support.hpp"

namespace imrad {
namespace {

using test::expect_one_line_with;
using test::input_error_of;
using test::scene_error;
using test::SceneDir;

TEST(SectionErrors, Luminaires) {
  SceneDir dir;
  const auto luminaire_error = [&](const std::string& fields) {
    return scene_error(dir, R"({"luminaires": [{"name": "L1", )" + fields + "}]}");
  };
  const std::string iso = R"("photometry": {"type": "isotropic", "candela": 10})";
  expect_one_line_with(scene_error(dir, R"({"luminaires": [{"position": [0,0,0]}]})"),
                       {"scene.json: /luminaires/0: missing required key \"name\""});
  expect_one_line_with(
      scene_error(
          dir,
          R"({"luminaires": [{"name": "L", "position": [0,0,0], "photometry": {"type": "isotropic", "candela": 1}},
                                          {"name": "L", "position": [0,0,0], "photometry": {"type": "isotropic", "candela": 1}}]})"),
      {"scene.json: /luminaires/1/name: duplicate luminaire name 'L'"});
  expect_one_line_with(
      luminaire_error(R"("position": [0,0,0], "photometry": {"type": "spot", "candela": 10})"),
      {"/luminaires/0/photometry/type: expected \"isotropic\" or \"lambertian\", got \"spot\""});
  expect_one_line_with(
      luminaire_error(R"("position": [0,0,0], "photometry": {"type": "isotropic", "candela": 0})"),
      {"/luminaires/0/photometry/candela: expected a number > 0, got 0"});
  expect_one_line_with(luminaire_error(R"("position": [0,0,0], "photometry": "ies/none.ies")"),
                       {"/luminaires/0/photometry: cannot open 'ies/none.ies' (resolved to "});
  expect_one_line_with(luminaire_error(iso + R"(, "position": [0,0,0], "aim": [0,0,0])"),
                       {"/luminaires/0/aim: expected a non-zero direction"});
  expect_one_line_with(luminaire_error(iso + R"(, "position": [0,0,0], "lumens": -3)"),
                       {"/luminaires/0/lumens: expected a number > 0, got -3"});
  expect_one_line_with(luminaire_error(iso + R"(, "position": [0,0,0], "spectrum": "B")"),
                       {"/luminaires/0/spectrum: expected \"A\", \"D65\", \"E\" or an array of 1"});
  expect_one_line_with(luminaire_error(iso + R"(, "position": [0,0,0], "spectrum": [0])"),
                       {"/luminaires/0/spectrum: ", "no visible power"});
  expect_one_line_with(luminaire_error(iso), {"/luminaires/0: missing required key \"position\""});
}

TEST(SectionErrors, Sky) {
  SceneDir dir;
  const auto sky_error = [&](const std::string& sky) {
    return scene_error(dir, R"({"sky": )" + sky + "}");
  };
  expect_one_line_with(sky_error(R"({"type": 16, "diffuse_horizontal_lux": 1})"),
                       {"scene.json: /sky/type: expected a CIE sky type 1..15", "got 16"});
  expect_one_line_with(sky_error(R"({"type": "clear", "diffuse_horizontal_lux": 1})"),
                       {"/sky/type: expected a CIE sky type", "got \"clear\""});
  expect_one_line_with(sky_error(R"({"type": 1})"),
                       {"/sky: missing required key \"diffuse_horizontal_lux\""});
  expect_one_line_with(sky_error(R"({"diffuse_horizontal_lux": 1, "ground_reflectance": 1})"),
                       {"/sky/ground_reflectance: expected a number in [0, 1), got 1"});
  expect_one_line_with(
      sky_error(
          R"({"diffuse_horizontal_lux": 1, "sun": {"altitude_deg": 95, "azimuth_deg": 0, "direct_normal_lux": 1}})"),
      {"/sky/sun/altitude_deg: expected a number in [-90, 90], got 95"});
  expect_one_line_with(
      sky_error(R"({"diffuse_horizontal_lux": 1, "sun": {"altitude_deg": 5, "azimuth_deg": 0}})"),
      {"/sky/sun: missing required key \"direct_normal_lux\""});
  expect_one_line_with(
      sky_error(
          R"({"diffuse_horizontal_lux": 1, "sun": {"altitude_deg": 5, "latitude": 4, "direct_normal_lux": 1}})"),
      {"/sky/sun: give the sun either by"});
  expect_one_line_with(
      sky_error(
          R"({"diffuse_horizontal_lux": 1, "sun": {"latitude": 45, "longitude": 0, "utc_offset_h": 0,
                    "datetime": "2026-02-29T12:00", "direct_normal_lux": 1}})"),
      {"/sky/sun/datetime: expected a local date and time \"YYYY-MM-DDTHH:MM\" with a day 01..28",
       "got \"2026-02-29T12:00\""});
  expect_one_line_with(
      sky_error(
          R"({"diffuse_horizontal_lux": 1, "sun": {"latitude": 45, "longitude": 0, "utc_offset_h": 0,
                    "datetime": "2026-06-21 12:00", "direct_normal_lux": 1}})"),
      {"/sky/sun/datetime: expected a local date and time"});
  expect_one_line_with(
      sky_error(
          R"({"diffuse_horizontal_lux": 1, "sun": {"latitude": 45, "longitude": 0, "direct_normal_lux": 1}})"),
      {"/sky/sun: missing required key \"utc_offset_h\""});
  expect_one_line_with(
      sky_error(R"({"diffuse_horizontal_lux": 1, "layers": {"sky": "a", "sun": "a"}})"),
      {"/sky/layers: sky and sun need layers of their own"});
  // A sky layer must not be a geometry layer.
  expect_one_line_with(scene_error(dir, R"({"materials": {"m": {"reflectance": 0.5}},
      "geometry": [{"polygon": [[0,0,0],[1,0,0],[0,1,0]], "layer": "sky", "material": "m"}],
      "sky": {"diffuse_horizontal_lux": 1}})"),
                       {"scene.json: /sky: layer 'sky' already holds surfaces or luminaires"});
}

TEST(SectionErrors, GridsAndSolver) {
  SceneDir dir;
  const auto grid_error = [&](const std::string& fields) {
    return scene_error(
        dir, R"({"grids": [{"origin": [0,0,0], "u": [1,0,0], "v": [0,1,0], )" + fields + "}]}");
  };
  expect_one_line_with(
      grid_error(R"("name": "a/b", "nu": 2, "nv": 2, "normal": [0,0,1])"),
      {"scene.json: /grids/0/name: expected a name usable as a file name", "got \"a/b\""});
  expect_one_line_with(grid_error(R"("name": "g", "nu": 0, "nv": 2, "normal": [0,0,1])"),
                       {"/grids/0/nu: expected an integer in [1, 1000000], got 0"});
  expect_one_line_with(grid_error(R"("name": "g", "nu": 1.5, "nv": 2, "normal": [0,0,1])"),
                       {"/grids/0/nu: expected an integer", "got 1.5"});
  expect_one_line_with(grid_error(R"("name": "g", "nu": 1, "nv": 2, "normal": [0,0,0])"),
                       {"/grids/0/normal: expected a non-zero direction"});
  expect_one_line_with(grid_error(R"("name": "g", "nu": 1, "nv": 2)"),
                       {"/grids/0: missing required key \"normal\""});
  expect_one_line_with(
      scene_error(
          dir,
          R"({"grids": [{"name": "g", "origin": [0,0,0], "u": [1,0,0], "v": [0,1,0], "nu": 1, "nv": 1, "normal": [0,0,1]},
                                     {"name": "g", "origin": [0,0,0], "u": [1,0,0], "v": [0,1,0], "nu": 1, "nv": 1, "normal": [0,0,1]}]})"),
      {"/grids/1/name: duplicate grid name 'g'"});
  const auto solver_error = [&](const std::string& fields) {
    return scene_error(dir, R"({"solver": {)" + fields + "}}");
  };
  expect_one_line_with(
      solver_error(R"("method": "radiosity")"),
      {"scene.json: /solver/method: expected \"im\" or \"hr\", got \"radiosity\""});
  expect_one_line_with(solver_error(R"("relative_error": 0)"),
                       {"/solver/relative_error: expected a number in (0, 1), got 0"});
  expect_one_line_with(solver_error(R"("convergence": 1)"),
                       {"/solver/convergence: expected a number in (0, 1), got 1"});
  expect_one_line_with(solver_error(R"("min_sample_distance": 0)"),
                       {"/solver/min_sample_distance: expected a number > 0, got 0"});
  expect_one_line_with(solver_error(R"("max_samples_per_patch": 0)"),
                       {"/solver/max_samples_per_patch: expected an integer >= 1, got 0"});
  expect_one_line_with(solver_error(R"("max_iterations": 2.5)"),
                       {"/solver/max_iterations: expected an integer"});
  expect_one_line_with(solver_error(R"("threads": -1)"),
                       {"/solver/threads: expected an integer >= 0, got -1"});
  expect_one_line_with(
      solver_error(R"("threads": 3000000000)"),
      {"/solver/threads: expected an integer >= 0 (at most 2147483647), got 3000000000"});
  expect_one_line_with(solver_error(R"("seed": -1)"),
                       {"/solver/seed: expected an integer in [0, 4294967295]"});
}

TEST(SectionErrors, Changes) {
  SceneDir dir;
  const std::string base = R"("materials": {"m": {"reflectance": 0.5}},
    "geometry": [{"polygon": [[0,0,0],[1,0,0],[0,1,0]], "layer": "walls", "material": "m"}],
    "luminaires": [{"name": "L1", "layer": "downlights", "photometry": {"type": "isotropic", "candela": 1},
                    "position": [0,0,1]}])";
  const auto change_error = [&](const std::string& changes) {
    return scene_error(dir, "{" + base + R"(, "changes": [)" + changes + "]}");
  };
  expect_one_line_with(
      change_error(R"({"op": "paint"})"),
      {"scene.json: /changes/0/op: expected one of set_reflectance", "got \"paint\""});
  expect_one_line_with(change_error(R"({"layer": "walls"})"),
                       {"/changes/0: missing required key \"op\""});
  expect_one_line_with(change_error(R"({"op": "set_reflectance", "layer": "wals", "value": 0.5})"),
                       {"/changes/0/layer: no layer 'wals'", "walls"});
  expect_one_line_with(
      change_error(R"({"op": "set_reflectance", "layer": "downlights", "value": 0.5})"),
      {"/changes/0/layer: layer 'downlights' has no surfaces"});
  expect_one_line_with(change_error(R"({"op": "set_reflectance", "layer": "walls", "value": 1})"),
                       {"/changes/0/value: expected a number in [0, 1)"});
  expect_one_line_with(change_error(R"({"op": "scale_flux", "layer": "walls", "factor": 2})"),
                       {"/changes/0/layer: layer 'walls' emits no light"});
  expect_one_line_with(change_error(R"({"op": "scale_flux", "layer": "downlights", "factor": -2})"),
                       {"/changes/0/factor: expected a number >= 0, got -2"});
  expect_one_line_with(change_error(R"({"op": "aim", "luminaire": "L2", "aim": [0,0,-1]})"),
                       {"/changes/0/luminaire: no luminaire 'L2'", "L1"});
  expect_one_line_with(
      change_error(R"({"op": "set_spectrum", "luminaire": "L1", "spectrum": "F11"})"),
      {"/changes/0/spectrum: expected \"A\", \"D65\", \"E\""});
  expect_one_line_with(
      change_error(R"({"op": "set_photometry", "luminaire": "L1", "photometry": "wide.ies"})"),
      {"/changes/0/photometry: cannot open 'wide.ies'"});
  expect_one_line_with(change_error(R"({"op": "set_sun", "altitude_deg": 3})"),
                       {"/changes/0/op: needs a \"sky\" in the scene"});
  expect_one_line_with(change_error(R"({"op": "move", "layer": "walls"})"),
                       {"/changes/0: move needs \"translate\" and/or \"rotate_deg\""});
  expect_one_line_with(
      change_error(R"({"op": "move", "layer": "walls", "translate": [1,0,0], "scale": 2})"),
      {"/changes/0/scale: unknown key"});
  expect_one_line_with(
      change_error(
          R"({"op": "remove", "layer": "walls"}, {"op": "move", "layer": "walls", "translate": [1,0,0]})"),
      {"/changes/1/layer: no layer 'walls' at this point"});
  expect_one_line_with(
      change_error(
          R"({"op": "remove", "layer": "downlights"}, {"op": "lumens", "luminaire": "L1", "lumens": 5})"),
      {"/changes/1/luminaire: no luminaire 'L1' at this point"});
  expect_one_line_with(
      change_error(
          R"({"op": "add", "geometry": {"polygon": [[0,0,0],[1,0,0],[2,0,0]], "material": "m"}})"),
      {"scene.json: /changes/0/geometry/polygon: polygon has zero area"});
  // An added layer can be changed by later changes.
  EXPECT_NO_THROW(dir.parse("{" + base + R"(, "changes": [
      {"op": "add", "geometry": {"polygon": [[0,0,1],[1,0,1],[0,1,1]], "layer": "shelf", "material": "m"}},
      {"op": "move", "layer": "shelf", "rotate_deg": [0, 0, 90]}]})"));
}

TEST(SectionErrors, MissingSceneFile) {
  SceneDir dir;
  const std::filesystem::path path = dir.path() / "none.json";
  const std::string message = input_error_of([&] { load_scene(path); });
  expect_one_line_with(message, {path.string() + ": cannot open", "resolved to"});
}

}  // namespace
}  // namespace imrad
