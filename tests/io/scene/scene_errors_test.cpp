// Bad scene files (syntax, materials, geometry, OBJ/MTL): every error is one line naming the file,
// the JSON path (or OBJ/MTL line) and what is expected.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/geometry/polygon.hpp"
#include "tests/io/scene/scene_test_support.hpp"

namespace imrad {
namespace {

using test::expect_one_line_with;
using test::scene_error;
using test::SceneDir;

// A scene with one material and one placeholder for a geometry entry.
std::string with_geometry(const std::string& entry) {
  return R"({"materials": {"m": {"reflectance": 0.5}}, "geometry": [)" + entry + "]}";
}

TEST(SceneErrors, InvalidJsonNamesLineAndColumn) {
  SceneDir dir;
  const std::string message = scene_error(dir, "{\n  \"name\": \"x\",\n  oops\n}\n");
  // 'o' of "oops" is the first bad character: line 3, column 3.
  EXPECT_EQ(message.rfind("scene.json:3:3: invalid JSON: ", 0), 0u) << message;
  expect_one_line_with(message, {"syntax error"});
}

TEST(SceneErrors, DuplicateKeyNamesItsPath) {
  SceneDir dir;
  const std::string message =
      scene_error(dir, R"({"materials": {"m": {"reflectance": 0.5, "reflectance": 0.6}}})");
  EXPECT_EQ(message, "scene.json: /materials/m/reflectance: duplicate key");
}

TEST(SceneErrors, DuplicateKeyInsideArraysNamesTheIndex) {
  SceneDir dir;
  const std::string message =
      scene_error(dir, R"({"grids": [{"name": "a"}, [1, {"x": 1}], {"name": "b", "name": "c"}]})");
  EXPECT_EQ(message, "scene.json: /grids/2/name: duplicate key");
}

TEST(SceneErrors, TopLevelMustBeAnObject) {
  SceneDir dir;
  expect_one_line_with(scene_error(dir, "[1, 2]"),
                       {"scene.json: ", "expected a JSON object", "got [1,2]"});
}

TEST(SceneErrors, UnknownKeyListsTheKnownOnes) {
  SceneDir dir;
  EXPECT_EQ(
      scene_error(dir, R"({"solver": {"relative_eror": 0.1}})"),
      "scene.json: /solver/relative_eror: unknown key (expected one of: method, hr_criterion, "
      "relative_error, max_samples_per_patch, min_sample_distance, convergence, "
      "max_iterations, discontinuity_meshing, threads, seed)");
  expect_one_line_with(scene_error(dir, R"({"nmae": "x"})"),
                       {"scene.json: /nmae: unknown key (expected one of: name, spectrum"});
}

TEST(SceneErrors, ReflectanceOutOfRangeOrWrongLength) {
  SceneDir dir;
  EXPECT_EQ(scene_error(dir, R"({"spectrum": {"bands_nm": [460, 550, 610]},
                                 "materials": {"white_paint": {"reflectance": 1.2}}})"),
            "scene.json: /materials/white_paint/reflectance: expected a number in [0, 1) or an "
            "array of 3 numbers in [0, 1), got 1.2");
  expect_one_line_with(
      scene_error(dir, R"({"spectrum": {"bands_nm": [460, 550, 610]},
                                 "materials": {"m": {"reflectance": [0.1, 0.2]}}})"),
      {"scene.json: /materials/m/reflectance: expected", "array of 3", "got [0.1,0.2]"});
  expect_one_line_with(
      scene_error(dir, R"({"spectrum": {"bands_nm": [460, 550, 610]},
                                 "materials": {"m": {"reflectance": [0.1, 1, 0.2]}}})"),
      {"scene.json: /materials/m/reflectance/1: expected a number in [0, 1), got 1"});
  expect_one_line_with(scene_error(dir, R"({"materials": {"m": {"reflectance": "white"}}})"),
                       {"/materials/m/reflectance: expected a number in [0, 1)", "got \"white\""});
}

TEST(SceneErrors, MaterialKeys) {
  SceneDir dir;
  expect_one_line_with(scene_error(dir, R"({"materials": {"m": {"exitance_lm_m2": -1}}})"),
                       {"/materials/m/exitance_lm_m2: expected a number >= 0, got -1"});
  expect_one_line_with(scene_error(dir, R"({"materials": {"m": {"transmittance": 0.5}}})"),
                       {"/materials/m/transmittance: ", "portal"});
  expect_one_line_with(
      scene_error(dir, R"({"materials": {"m": {"portal": true, "transmittance": 1.5}}})"),
      {"/materials/m/transmittance: expected a number in [0, 1], got 1.5"});
  expect_one_line_with(scene_error(dir, R"({"materials": {"m": {"portal": 1}}})"),
                       {"/materials/m/portal: expected true or false, got 1"});
}

TEST(SceneErrors, SpectrumBands) {
  SceneDir dir;
  expect_one_line_with(scene_error(dir, R"({"spectrum": {"bands_nm": [550, 460]}})"),
                       {"scene.json: /spectrum/bands_nm/1: ", "ascending", "got 460"});
  expect_one_line_with(scene_error(dir, R"({"spectrum": {"bands_nm": [-5, 460]}})"),
                       {"/spectrum/bands_nm/0: expected a number > 0, got -5"});
  expect_one_line_with(scene_error(dir, R"({"spectrum": {"bands_nm": []}})"),
                       {"/spectrum/bands_nm: expected a non-empty array"});
  expect_one_line_with(scene_error(dir, R"({"spectrum": {"bands_nm": [900, 1000]}})"),
                       {"/spectrum/bands_nm: ", "visible"});
}

TEST(SceneErrors, GeometryEntryKinds) {
  SceneDir dir;
  expect_one_line_with(
      scene_error(dir, with_geometry(R"({"material": "m"})")),
      {"scene.json: /geometry/0: expected exactly one of \"obj\", \"polygon\" or \"box\""});
  expect_one_line_with(
      scene_error(
          dir,
          with_geometry(R"({"polygon": [[0,0,0],[1,0,0],[0,1,0]], "box": {}, "material": "m"})")),
      {"/geometry/0: expected exactly one of"});
  expect_one_line_with(
      scene_error(
          dir, with_geometry(
                   R"({"polygon": [[0,0,0],[1,0,0],[0,1,0]], "inward": true, "material": "m"})")),
      {"/geometry/0/inward: ", "box"});
  expect_one_line_with(scene_error(dir, with_geometry(R"({"polygon": [[0,0,0],[1,0,0],[0,1,0]]})")),
                       {"/geometry/0: missing required key \"material\""});
  expect_one_line_with(
      scene_error(dir,
                  with_geometry(R"({"polygon": [[0,0,0],[1,0,0],[0,1,0]], "material": "steel"})")),
      {"/geometry/0/material: material 'steel' is not defined"});
  expect_one_line_with(
      scene_error(dir,
                  with_geometry(R"({"box": {"min": [0,0,0], "max": [1,0,1]}, "material": "m"})")),
      {"/geometry/0/box/max: expected each coordinate greater than min's", "got [1,0,1]"});
  expect_one_line_with(
      scene_error(
          dir,
          with_geometry(
              R"({"polygon": [[0,0,0],[1,0,0],[0,1,0]], "material": "m", "transform": {"scale": 0}})")),
      {"/geometry/0/transform/scale: expected a non-zero number"});
  expect_one_line_with(
      scene_error(
          dir,
          with_geometry(
              R"({"polygon": [[0,0,0],[1,0,0],[0,1,0]], "material": "m", "transform": {"rotate": [0,0,1]}})")),
      {"/geometry/0/transform/rotate: unknown key (expected one of: scale, rotate_deg, "
       "translate)"});
}

TEST(SceneErrors, PolygonChecks) {
  SceneDir dir;
  const auto polygon_error = [&](const std::string& points) {
    return scene_error(dir, with_geometry(R"({"polygon": )" + points + R"(, "material": "m"})"));
  };
  expect_one_line_with(polygon_error("[[0,0,0],[1,0,0]]"),
                       {"scene.json: /geometry/0/polygon: expected an array of at least 3 points"});
  expect_one_line_with(polygon_error("[[0,0,0],[1,0],[0,1,0]]"),
                       {"/geometry/0/polygon/1: expected an array of 3 numbers, got [1,0]"});
  expect_one_line_with(polygon_error("[[0,0,0],[0,0,0],[1,0,0],[1,0,0]]"),
                       {"/geometry/0/polygon: polygon has 2 distinct vertices, at least 3"});
  EXPECT_EQ(polygon_error("[[0,0,0],[1,0,0],[2,0,0]]"),
            "scene.json: /geometry/0/polygon: polygon has zero area");
  // 2.5 cm off its plane over 1.4 m: beyond what a CAD export's rounding explains (1e-2).
  expect_one_line_with(polygon_error("[[0,0,0],[1,0,0],[1,1,0.1],[0,1,0]]"),
                       {"/geometry/0/polygon: polygon is not planar", "more than 0.01"});
  // A pentagram turns left everywhere but winds twice.
  expect_one_line_with(
      polygon_error(
          "[[0,1,0],[0.5878,-0.809,0],[-0.9511,0.309,0],[0.9511,0.309,0],[-0.5878,-0.809,0]]"),
      {"/geometry/0/polygon: polygon is self-intersecting"});
  expect_one_line_with(polygon_error("[[0,0,0],[4,0,0],[4,4,0],[2,-1,0],[0,4,0]]"),
                       {"/geometry/0/polygon: polygon is self-intersecting"});
  // JSON cannot say NaN; a huge number is refused by the parser, with its position.
  expect_one_line_with(polygon_error("[[0,0,0],[1e999,0,0],[0,1,0]]"),
                       {"scene.json:1:", "invalid JSON: number overflow", "1e999"});
}

TEST(SceneErrors, MissingObjFileIsResolvedInTheMessage) {
  SceneDir dir;
  const std::string message =
      scene_error(dir, R"({"geometry": [{"obj": "room.obj", "material": "m"}]})");
  const std::string resolved = (dir.path() / "room.obj").lexically_normal().string();
  EXPECT_EQ(message,
            "scene.json: /geometry/0/obj: cannot open 'room.obj' (resolved to " + resolved + ")");
}

TEST(SceneErrors, ObjFaceChecksNameTheLine) {
  SceneDir dir;
  const auto obj_error = [&](const std::string& obj,
                             const std::string& entry_extra = R"(, "material": "m")") {
    dir.write("room.obj", obj);
    return scene_error(dir, with_geometry(R"({"obj": "room.obj")" + entry_extra + "}"));
  };
  expect_one_line_with(obj_error("v 0 0 0\nv 1 0 0\nv 1 1 1\nv 0 1 0\nf 1 2 3 4\n"),
                       {"room.obj:5: face is not planar"});
  expect_one_line_with(obj_error("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"),
                       {"room.obj:2: vertex coordinate is NaN or infinite"});
  expect_one_line_with(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n"),
                       {"room.obj:4: vertex index 7 out of range (the file has 3 vertices)"});
  expect_one_line_with(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"),
                       {"room.obj:4: vertex index 0"});
  expect_one_line_with(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 -2 -1\n"),
                       {"room.obj:4: relative vertex index -4"});
  expect_one_line_with(obj_error("v 0 0 0\nv 1 0 0\nf 1 2\n"), {"room.obj:3: face has 2 vertices"});
  expect_one_line_with(obj_error("v 0 x 0\n"), {"room.obj:1: expected 'v x y z', got 'x'"});
  expect_one_line_with(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", ""),
                       {"room.obj:4: face has no material", "/geometry/0"});
  expect_one_line_with(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl oak\nf 1 2 3\n", ""),
                       {"room.obj:5: material 'oak' (usemtl) is defined neither in scene.json"});
  expect_one_line_with(obj_error("cstype bspline\n"), {"room.obj:1: free-form geometry"});
}

TEST(SceneErrors, MtlProblemsNameTheMtlLine) {
  SceneDir dir;
  dir.write("room.obj", "mtllib room.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl bright\nf 1 2 3\n");
  dir.write("room.mtl", "newmtl bright\nKd 1 1 1\n");
  expect_one_line_with(scene_error(dir, R"({"geometry": [{"obj": "room.obj"}]})"),
                       {"room.mtl:2: Kd of material 'bright' has mean 1", "< 1"});
  dir.write("room.mtl", "newmtl bright\nKd 0.5 x 0.5\n");
  expect_one_line_with(scene_error(dir, R"({"geometry": [{"obj": "room.obj"}]})"),
                       {"room.mtl:2: expected 'Kd r g b'"});
  // A missing .mtl matters only when a material has to come from it.
  std::filesystem::remove(dir.path() / "room.mtl");
  expect_one_line_with(scene_error(dir, R"({"geometry": [{"obj": "room.obj"}]})"),
                       {"room.obj:6: material 'bright'", "room.obj:1: cannot open 'room.mtl'"});
  EXPECT_NO_THROW(dir.parse(R"({"materials": {"bright": {"reflectance": 0.7}},
                                "geometry": [{"obj": "room.obj"}]})"));
}

}  // namespace
}  // namespace imrad

namespace imrad {
namespace {

// CAD exports as they are: the Cornell box's left wall is 5 mm off planar over 2.84 m, and
// exporters leave zero-area triangles behind. Each is repaired with one warning naming the
// file and line; the light is the same (the triangles cover the same area).
TEST(SceneRepairs, CadFacesSlightlyOffPlanarAreTriangulatedAndDegenerateOnesSkipped) {
  test::SceneDir dir;
  dir.write("room.obj",
            "v 0 0 0\nv 2.84 0 0\nv 2.84 0.005 2.84\nv 0 0 2.84\n"  // a wall 5 mm off
            "v 0 0 0\nv 1 0 0\nv 2 0 0\n"                           // collinear
            "v 0 1 0\nv 1 1 0\nv 0 2 0\n"
            "f 1 2 3 4\nf 5 6 7\nf 8 9 10\n");
  const SceneFile file = dir.parse_file(
      R"({"materials": {"m": {"reflectance": 0.5}}, "geometry": [{"obj": "room.obj", "material": "m"}]})");
  ASSERT_EQ(file.warnings.size(), 2u);
  EXPECT_NE(file.warnings[0].find("room.obj:11: face is 0.00125 m off planar over its 4.02 m"),
            std::string::npos)
      << file.warnings[0];
  EXPECT_NE(file.warnings[0].find("split into 2 planar triangles"), std::string::npos);
  EXPECT_NE(file.warnings[1].find("room.obj:12: face has zero area"), std::string::npos)
      << file.warnings[1];
  ASSERT_EQ(file.scene.surfaces.size(), 3u);  // two triangles of the wall, the good triangle
  double wall_area = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    const InputSurface& t = file.scene.surfaces[i];
    EXPECT_EQ(t.vertices.size(), 3u);
    EXPECT_LT(planarity_deviation(t.vertices), 1e-12);
    EXPECT_LT(t.normal.y(), -0.99);  // the side the face was wound towards
    wall_area += t.area_m2;
  }
  // The two triangles cover the quad: its area is that of the planar 2.84 m square tilted by
  // 5 mm, within the triangles' fold (relative 1e-6).
  EXPECT_NEAR(wall_area, 2.84 * std::hypot(2.84, 0.005), 1e-6 * wall_area);
  EXPECT_EQ(file.scene.surfaces[2].origin, "room.obj:13");
}

}  // namespace
}  // namespace imrad
