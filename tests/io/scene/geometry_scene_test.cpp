// Geometry entries of good scenes: polygon, box, obj, transform, two_sided, layers, materials.
#include <gtest/gtest.h>

#include "solver/geometry/polygon.hpp"
#include "solver/photometry/spectrum.hpp"
#include "tests/io/scene/scene_test_support.hpp"

namespace imrad {
namespace {

using test::SceneDir;

// Sums of a few products of exact decimal inputs: rounding error only.
constexpr double kRoundoff = 1e-12;

double pieces_area(const InputSurface& surface) {
  double sum = 0.0;
  for (const auto& piece : surface.convex_pieces) sum += polygon_area(piece);
  return sum;
}

TEST(GeometryScene, PolygonEntryIsOneSurfaceWithNewellNormalAndArea) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({
    "materials": {"white": {"reflectance": 0.8}},
    "geometry": [{"polygon": [[0,0,0],[4,0,0],[4,3,0],[0,3,0]], "layer": "floor", "material": "white"}]
  })");
  ASSERT_EQ(scene.surfaces.size(), 1u);
  const InputSurface& s = scene.surfaces[0];
  EXPECT_EQ(s.id, 0);
  EXPECT_EQ(s.vertices.size(), 4u);
  EXPECT_EQ(s.normal, Vec3(0, 0, 1));  // Newell of an axis-aligned rectangle is exact
  EXPECT_DOUBLE_EQ(s.area_m2, 12.0);
  ASSERT_EQ(s.convex_pieces.size(), 1u);
  EXPECT_EQ(s.convex_pieces[0], s.vertices);  // convex input passes through unchanged
  EXPECT_EQ(s.origin, "scene.json:/geometry/0");
  ASSERT_EQ(scene.layers.size(), 1u);
  EXPECT_EQ(scene.layers[0].name, "floor");
  EXPECT_EQ(scene.materials[static_cast<std::size_t>(s.material)].name, "white");
  EXPECT_EQ(scene.name, "scene");  // the file's stem when "name" is absent
}

TEST(GeometryScene, DefaultSpectrumIsOneGreyBand) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({"materials": {"m": {"reflectance": 0.3}},
    "geometry": [{"polygon": [[0,0,0],[1,0,0],[0,1,0]], "material": "m"}]})");
  EXPECT_EQ(scene.spectrum.bands_nm, std::vector<double>{555.0});
  EXPECT_EQ(scene.spectrum.photopic_weights, std::vector<double>{1.0});
  EXPECT_FALSE(scene.spectrum.declared);
  EXPECT_EQ(scene.materials[0].reflectance, std::vector<double>{0.3});
  // No layer named anywhere: "default".
  ASSERT_EQ(scene.layers.size(), 1u);
  EXPECT_EQ(scene.layers[0].name, "default");
}

TEST(GeometryScene, NonConvexLShapeSplitsIntoConvexPiecesOfTheSameArea) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({
    "materials": {"m": {"reflectance": 0.5}},
    "geometry": [{"polygon": [[0,0,0],[2,0,0],[2,1,0],[1,1,0],[1,2,0],[0,2,0]], "material": "m"}]
  })");
  const InputSurface& s = scene.surfaces.at(0);
  EXPECT_DOUBLE_EQ(s.area_m2, 3.0);
  EXPECT_GE(s.convex_pieces.size(), 2u);
  for (const auto& piece : s.convex_pieces) {
    EXPECT_TRUE(is_convex(piece, s.normal));
    EXPECT_GT(newell_vector(piece).dot(s.normal), 0.0);  // CCW about the normal
  }
  EXPECT_NEAR(pieces_area(s), s.area_m2, kRoundoff * s.area_m2);
}

TEST(GeometryScene, BoxOutwardNormalsPointOutAndInwardIn) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({
    "materials": {"m": {"reflectance": 0.5}},
    "geometry": [
      {"box": {"min": [0,0,0], "max": [4,3,2.5]}, "layer": "out", "material": "m"},
      {"box": {"min": [0,0,0], "max": [4,3,2.5]}, "layer": "in", "material": "m", "inward": true}
    ]
  })");
  ASSERT_EQ(scene.surfaces.size(), 12u);
  const Vec3 centre(2, 1.5, 1.25);
  double total_out = 0.0;
  for (const InputSurface& s : scene.surfaces) {
    const bool inward = scene.layers[static_cast<std::size_t>(s.layer)].name == "in";
    const Vec3 outward = polygon_centroid(s.vertices) - centre;
    // Axis-aligned faces: the normal is exactly ± an axis, parallel to centroid − centre.
    EXPECT_NEAR(std::abs(s.normal.dot(outward.normalized())), 1.0, kRoundoff);
    if (inward)
      EXPECT_LT(s.normal.dot(outward), 0.0) << s.origin;
    else
      EXPECT_GT(s.normal.dot(outward), 0.0) << s.origin;
    if (!inward) total_out += s.area_m2;
  }
  EXPECT_NEAR(total_out, 2 * (4 * 3 + 4 * 2.5 + 3 * 2.5), kRoundoff * total_out);
  EXPECT_EQ(scene.surfaces[0].origin, "scene.json:/geometry/0 (-x)");
  EXPECT_EQ(scene.surfaces[0].normal, Vec3(-1, 0, 0));
}

TEST(GeometryScene, TwoSidedAddsTheReversedBackFace) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({
    "materials": {"m": {"reflectance": 0.5}},
    "geometry": [{"polygon": [[0,0,1],[1,0,1],[1,1,1],[0,1,1]], "material": "m", "two_sided": true}]
  })");
  ASSERT_EQ(scene.surfaces.size(), 2u);
  const InputSurface& front = scene.surfaces[0];
  const InputSurface& back = scene.surfaces[1];
  EXPECT_EQ(back.id, 1);
  EXPECT_EQ(back.normal, -front.normal);
  EXPECT_EQ(back.area_m2, front.area_m2);
  const Polygon reversed(front.vertices.rbegin(), front.vertices.rend());
  EXPECT_EQ(back.vertices, reversed);
  EXPECT_EQ(back.convex_pieces.at(0), reversed);
  EXPECT_GT(newell_vector(back.vertices).dot(back.normal), 0.0);
}

TEST(GeometryScene, TransformScalesThenRotatesXThenYThenZThenTranslates) {
  SceneDir dir;
  // Unit square in z = 0. With rotate X 90° then Y 90°: (0,1,0) → (0,0,1) → (1,0,0); the other
  // order would give (0,0,1).
  const Scene scene = dir.parse(R"({
    "materials": {"m": {"reflectance": 0.5}},
    "geometry": [{"polygon": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "material": "m",
                  "transform": {"scale": 2, "rotate_deg": [90, 90, 0], "translate": [1, 2, 3]}}]
  })");
  const InputSurface& s = scene.surfaces.at(0);
  // Multiples of 90° are exact, so are the vertices.
  EXPECT_EQ(s.vertices[0], Vec3(1, 2, 3));
  EXPECT_EQ(s.vertices[1], Vec3(1, 2, 1));  // (2,0,0): X90 keeps it, Y90 → (0,0,-2)
  EXPECT_EQ(s.vertices[3], Vec3(3, 2, 3));  // (0,2,0): X90 → (0,0,2), Y90 → (2,0,0)
  EXPECT_DOUBLE_EQ(s.area_m2, 4.0);
  // +z → X90 → (0,-1,0) → Y90 keeps it.
  EXPECT_NEAR((s.normal - Vec3(0, -1, 0)).norm(), 0.0, kRoundoff);
}

TEST(GeometryScene, MirroringScaleKeepsTheFrontSide) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({
    "materials": {"m": {"reflectance": 0.5}},
    "geometry": [{"polygon": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "material": "m",
                  "transform": {"scale": [-1, 1, 1]}}]
  })");
  // A mirror image of an upward face is still an upward face.
  EXPECT_EQ(scene.surfaces.at(0).normal, Vec3(0, 0, 1));
  EXPECT_DOUBLE_EQ(scene.surfaces.at(0).area_m2, 1.0);
}

TEST(GeometryScene, PerBandReflectanceIsExpandedOrKept) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({
    "spectrum": {"bands_nm": [460, 550, 610]},
    "materials": {"grey": {"reflectance": 0.5}, "red": {"reflectance": [0.05, 0.08, 0.6]},
                  "panel": {"reflectance": 0.0, "exitance_lm_m2": 10000},
                  "glazing": {"portal": true, "transmittance": 0.78}}
  })");
  ASSERT_EQ(scene.materials.size(), 4u);
  EXPECT_EQ(scene.materials[0].reflectance, (std::vector<double>{0.5, 0.5, 0.5}));
  EXPECT_EQ(scene.materials[1].reflectance, (std::vector<double>{0.05, 0.08, 0.6}));
  EXPECT_EQ(scene.materials[2].exitance_lm_m2, 10000.0);
  EXPECT_TRUE(scene.materials[3].portal);
  EXPECT_EQ(scene.materials[3].transmittance, 0.78);
  EXPECT_EQ(scene.materials[3].reflectance, (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_TRUE(scene.spectrum.declared);
  EXPECT_EQ(scene.spectrum.bands_nm, (std::vector<double>{460, 550, 610}));
  EXPECT_EQ(scene.spectrum.photopic_weights, photopic_weights({460, 550, 610}));
}

// An OBJ with groups, objects, usemtl and an .mtl whose Kd fills in an undefined material.
const char* const kRoomObj = R"(# a comment
mtllib room.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
vt 0 0
vn 0 0 1
s 1
o table
usemtl wood
f 1 2 3 4
g legs
f 1/1/1 2/1/1 6/1/1 5//1
usemtl white
f -6 -5 -1
l 1 2
o chair
f 1 2 3
)";
const char* const kRoomMtl = R"(newmtl wood
Ka 0 0 0
Kd 0.2 0.4 0.6
newmtl white
Kd 0.1 0.1 0.1
)";

TEST(GeometryScene, ObjLayersComeFromGroupThenObjectAndMaterialsFromUsemtlOrKd) {
  SceneDir dir;
  dir.write("models/room.obj", kRoomObj);
  dir.write("models/room.mtl", kRoomMtl);
  const Scene scene = dir.parse(R"({
    "materials": {"white": {"reflectance": 0.8}},
    "geometry": [{"obj": "models/room.obj"}]
  })");
  ASSERT_EQ(scene.surfaces.size(), 4u);
  const auto layer_of = [&](std::size_t i) {
    return scene.layers[static_cast<std::size_t>(scene.surfaces[i].layer)].name;
  };
  const auto material_of = [&](std::size_t i) {
    return scene.materials[static_cast<std::size_t>(scene.surfaces[i].material)];
  };
  EXPECT_EQ(layer_of(0), "table");  // o, no g yet
  EXPECT_EQ(layer_of(1), "legs");   // g wins over o
  EXPECT_EQ(layer_of(2), "legs");
  EXPECT_EQ(layer_of(3), "chair");  // a new o starts without the old g
  EXPECT_EQ(material_of(0).name, "wood");
  // Kd mean (0.2 + 0.4 + 0.6) / 3; one rounding of each sum.
  ASSERT_EQ(material_of(0).reflectance.size(), 1u);
  EXPECT_NEAR(material_of(0).reflectance[0], 0.4, 1e-15);
  EXPECT_EQ(material_of(1).name, "wood");
  // "white" is defined in the scene: the scene wins over the .mtl Kd.
  EXPECT_EQ(material_of(2).name, "white");
  EXPECT_EQ(material_of(2).reflectance, std::vector<double>{0.8});
  EXPECT_EQ(scene.surfaces[0].origin, "models/room.obj:14");
  EXPECT_EQ(scene.surfaces[2].origin, "models/room.obj:18");
  // -6 -5 -1 of 6 vertices are vertices 1, 2 and 6.
  EXPECT_EQ(scene.surfaces[2].vertices, (Polygon{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}}));
  ASSERT_EQ(scene.layers.size(), 3u);
  EXPECT_EQ(scene.layers[0].name, "table");
  EXPECT_EQ(scene.layers[1].name, "legs");
  EXPECT_EQ(scene.layers[2].name, "chair");
}

TEST(GeometryScene, EntryLayerAndMaterialOverrideTheObjs) {
  SceneDir dir;
  dir.write("room.obj", kRoomObj);
  dir.write("room.mtl", kRoomMtl);
  const Scene scene = dir.parse(R"({
    "materials": {"red": {"reflectance": 0.3}},
    "geometry": [{"obj": "room.obj", "layer": "chairs", "material": "red", "two_sided": true}]
  })");
  ASSERT_EQ(scene.surfaces.size(), 8u);
  for (const InputSurface& s : scene.surfaces) {
    EXPECT_EQ(scene.layers[static_cast<std::size_t>(s.layer)].name, "chairs");
    EXPECT_EQ(scene.materials[static_cast<std::size_t>(s.material)].name, "red");
  }
  EXPECT_EQ(scene.layers.size(), 1u);
  EXPECT_EQ(scene.materials.size(), 1u);  // no Kd material was needed
}

TEST(GeometryScene, ObjWithoutNamesUsesTheEntryLayerOrDefault) {
  SceneDir dir;
  dir.write("quad.obj", "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nf 1 2 3 4\n");
  const Scene scene = dir.parse(R"({
    "materials": {"m": {"reflectance": 0.2}},
    "geometry": [{"obj": "quad.obj", "material": "m"},
                 {"obj": "quad.obj", "material": "m", "layer": "ceiling",
                  "transform": {"translate": [0, 0, 3], "rotate_deg": [180, 0, 0]}}]
  })");
  ASSERT_EQ(scene.surfaces.size(), 2u);
  EXPECT_EQ(scene.layers[static_cast<std::size_t>(scene.surfaces[0].layer)].name, "default");
  EXPECT_EQ(scene.layers[static_cast<std::size_t>(scene.surfaces[1].layer)].name, "ceiling");
  EXPECT_EQ(scene.surfaces[0].vertices.size(), 4u);     // a quad is one input surface
  EXPECT_EQ(scene.surfaces[1].normal, Vec3(0, 0, -1));  // turned over: faces down
  EXPECT_EQ(scene.surfaces[1].vertices[2], Vec3(2, -2, 3));
}

TEST(GeometryScene, ObjFacesMayReferToVerticesGivenLater) {
  SceneDir dir;
  dir.write("late.obj", "usemtl m\nf 1 2 3\nv 0 0 0\nv 3 0 0\nv 0 2 0\n");
  const Scene scene = dir.parse(R"({"materials": {"m": {"reflectance": 0.2}},
    "geometry": [{"obj": "late.obj"}]})");
  ASSERT_EQ(scene.surfaces.size(), 1u);
  EXPECT_DOUBLE_EQ(scene.surfaces[0].area_m2, 3.0);
  EXPECT_EQ(scene.surfaces[0].origin, "late.obj:2");
}

TEST(GeometryScene, ConsecutiveDuplicateVerticesAreDropped) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({
    "materials": {"m": {"reflectance": 0.5}},
    "geometry": [{"polygon": [[0,0,0],[1,0,0],[1,0,0],[1,1,0],[0,1,0],[0,0,0]], "material": "m"}]
  })");
  EXPECT_EQ(scene.surfaces.at(0).vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(scene.surfaces.at(0).area_m2, 1.0);
}

}  // namespace
}  // namespace imrad
