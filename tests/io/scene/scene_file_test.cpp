// The example scene of SPEC.md §2, loaded from disk with its OBJ and IES files, and its summary.
#include <gtest/gtest.h>

#include "tests/io/scene/scene_test_support.hpp"

namespace imrad {
namespace {

using test::SceneDir;

const char* const kSpecScene = R"({
  "name": "office",
  "spectrum": {"bands_nm": [460, 550, 610]},
  "materials": {
    "white_paint": {"reflectance": 0.8},
    "red_fabric":  {"reflectance": [0.05, 0.08, 0.6]},
    "panel":       {"reflectance": 0.0, "exitance_lm_m2": 10000},
    "glazing":     {"portal": true, "transmittance": 0.78}
  },
  "geometry": [
    {"obj": "room.obj"},
    {"obj": "chair.obj", "layer": "chairs", "material": "red_fabric",
     "transform": {"scale": 1.0, "rotate_deg": [0, 0, 90], "translate": [1.2, 2.0, 0]}},
    {"polygon": [[0,0,0],[4,0,0],[4,3,0],[0,3,0]], "layer": "floor", "material": "white_paint"},
    {"box": {"min": [0,0,0], "max": [4,3,2.8]}, "inward": true, "layer": "walls",
     "material": "white_paint", "two_sided": false}
  ],
  "luminaires": [
    {"name": "L1", "layer": "downlights", "photometry": "ies/downlight.ies",
     "position": [2, 1.5, 2.75], "aim": [0, 0, -1], "spin_deg": 0,
     "lumens": 3000, "spectrum": "A"}
  ],
  "sky": {
    "type": 12,
    "diffuse_horizontal_lux": 10000,
    "sun": {"altitude_deg": 10, "azimuth_deg": 180, "direct_normal_lux": 60000},
    "ground_reflectance": 0.2,
    "layers": {"sky": "sky", "sun": "sun"}
  },
  "grids": [
    {"name": "workplane", "origin": [0.5, 0.5, 0.85], "u": [3, 0, 0], "v": [0, 2, 0],
     "nu": 31, "nv": 21, "normal": [0, 0, 1]}
  ],
  "solver": {
    "method": "im",
    "relative_error": 0.01,
    "max_samples_per_patch": 80,
    "min_sample_distance": 0.10,
    "convergence": 0.01,
    "max_iterations": 10000,
    "threads": 0,
    "seed": 1
  },
  "changes": [
    {"op": "set_reflectance", "layer": "walls", "value": 0.5},
    {"op": "scale_flux", "layer": "downlights", "factor": 0.5},
    {"op": "set_spectrum", "luminaire": "L1", "spectrum": "D65"},
    {"op": "set_photometry", "luminaire": "L1", "photometry": "ies/wide.ies"},
    {"op": "aim", "luminaire": "L1", "aim": [0.3, 0, -1]},
    {"op": "set_sun", "altitude_deg": 3},
    {"op": "remove", "layer": "chairs"},
    {"op": "add", "geometry": {"obj": "chair.obj", "layer": "chairs2", "material": "red_fabric"}},
    {"op": "move", "layer": "chairs2", "translate": [0.5, 0, 0]}
  ]
})";

// A window (portal) and a luminous ceiling panel in their own groups; materials from usemtl.
const char* const kRoomObj = R"(v 4 1 1
v 4 2 1
v 4 2 2
v 4 1 2
v 1 1 2.79
v 2 1 2.79
v 2 2 2.79
v 1 2 2.79
g window
usemtl glazing
f 1 4 3 2
g ceiling_panel
usemtl panel
f 5 8 7 6
)";

// A seat and a back: an L-shaped (non-convex) side panel in the x = 0 plane.
const char* const kChairObj = R"(o chair
v 0 0 0
v 0 0.5 0
v 0 0.5 0.45
v 0 0.1 0.45
v 0 0.1 0.9
v 0 0 0.9
f 1 2 3 4 5 6
)";

std::string ies(int peak_cd) {
  return "IESNA:LM-63-2002\n[TEST] test\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 10\n0 45 90\n0\n" +
         std::to_string(peak_cd) + " 50 0\n";
}

TEST(SceneFile, SpecExampleLoadsWithEveryPart) {
  SceneDir dir;
  dir.write("room.obj", kRoomObj);
  dir.write("chair.obj", kChairObj);
  dir.write("ies/downlight.ies", ies(100));
  dir.write("ies/wide.ies", ies(60));
  const std::filesystem::path path = dir.write("office.json", kSpecScene);
  const SceneFile file = load_scene_file(path);
  const Scene& scene = file.scene;

  EXPECT_EQ(scene.name, "office");
  EXPECT_EQ(scene.source_path, path.string());
  EXPECT_EQ(scene.band_count(), 3);
  // room.obj 2 + chair 1 + floor 1 + box 6.
  ASSERT_EQ(scene.surfaces.size(), 10u);
  std::vector<std::string> layer_names;
  for (const Layer& layer : scene.layers) layer_names.push_back(layer.name);
  EXPECT_EQ(layer_names, (std::vector<std::string>{"window", "ceiling_panel", "chairs", "floor",
                                                   "walls", "downlights", "sky", "sun"}));
  const InputSurface& window = scene.surfaces[0];
  EXPECT_TRUE(scene.materials[static_cast<std::size_t>(window.material)].portal);
  EXPECT_EQ(window.normal, Vec3(-1, 0, 0));  // into the room
  EXPECT_EQ(window.origin, "room.obj:11");
  // The chair side, turned 90° about z: the x = 0 plane becomes y = 2 after translation.
  const InputSurface& chair = scene.surfaces[2];
  EXPECT_NEAR(chair.area_m2, 0.5 * 0.45 + 0.1 * 0.45, 1e-12);  // two rectangles, roundoff
  EXPECT_GE(chair.convex_pieces.size(), 2u);
  for (const Vec3& p : chair.vertices) EXPECT_NEAR(p.y(), 2.0, 1e-12);
  EXPECT_EQ(scene.luminaires.at(0).photometry_source, "ies/downlight.ies");
  EXPECT_EQ(scene.luminaires.at(0).spectrum_name, "A");
  ASSERT_EQ(file.changes.size(), 9u);
  const auto& photometry = std::get<SetPhotometry>(file.changes[3].op);
  ASSERT_TRUE(photometry.photometry.has_value());
  EXPECT_EQ(photometry.photometry->at(0, 0), 60.0);
  EXPECT_EQ(photometry.source, "ies/wide.ies");
}

TEST(SceneFile, SummaryNamesTheEssentials) {
  SceneDir dir;
  dir.write("room.obj", kRoomObj);
  dir.write("chair.obj", kChairObj);
  dir.write("ies/downlight.ies", ies(100));
  dir.write("ies/wide.ies", ies(60));
  const SceneFile file = load_scene_file(dir.write("office.json", kSpecScene));
  const std::string summary = summarize_scene(file.scene, file.changes.size());
  for (const char* part :
       {"scene 'office'", "10 input surfaces in ", "walls (6 surfaces)", "downlights (1 luminaire)",
        "sky (sky)", "sun (sun)", "luminaires: 1, total 3000 lm", "white_paint (reflectance 0.8)",
        "red_fabric (reflectance [0.05, 0.08, 0.6])", "glazing (portal, transmittance 0.78)",
        "bounding box: [0, 0, 0] to [4, 3, 2.8] m", "spectrum: 3 bands (460, 550, 610 nm)",
        "sky: CIE standard sky type 12, 10000 lx diffuse horizontal",
        "sun at altitude 10°, azimuth 180°", "grids: workplane (31 × 21)", "changes: 9"})
    EXPECT_NE(summary.find(part), std::string::npos) << "missing '" << part << "' in:\n" << summary;
}

TEST(SceneFile, ObjWithoutMaterialAnywhereIsAnError) {
  SceneDir dir;
  dir.write("chair.obj", kChairObj);
  const std::string message = test::input_error_of(
      [&] { load_scene(dir.write("s.json", R"({"geometry": [{"obj": "chair.obj"}]})")); });
  test::expect_one_line_with(message, {"chair.obj:8: face has no material", "s.json: /geometry/0"});
}

}  // namespace
}  // namespace imrad
