// Luminaires, sky, grids, solver settings and changes of good scenes.
#include <gtest/gtest.h>

#include <numeric>

#include "solver/photometry/intensity_distribution.hpp"
#include "solver/photometry/spectrum.hpp"
#include "tests/io/scene/scene_test_support.hpp"

namespace imrad {
namespace {

using test::SceneDir;

// A minimal LM-63-2002 file: rotationally symmetric, 3 vertical angles, 1000 lm lamp.
const char* const kDownlightIes = R"(IESNA:LM-63-2002
[TEST] scene loader test
[MANUFAC] imrad
TILT=NONE
1 1000 1 3 1 1 2 0 0 0
1 1 10
0 45 90
0
100 80 0
)";

TEST(LuminaireScene, BuiltInPhotometryPlacementAndDefaults) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({
    "luminaires": [
      {"name": "L1", "layer": "downlights", "photometry": {"type": "isotropic", "candela": 100},
       "position": [2, 1.5, 2.75], "aim": [0, 0, -2], "spin_deg": 30, "lumens": 3000},
      {"name": "L2", "photometry": {"type": "lambertian", "candela": 50}, "position": [0, 0, 3],
       "aim": [3, 0, -4]}
    ]
  })");
  ASSERT_EQ(scene.luminaires.size(), 2u);
  const Luminaire& l1 = scene.luminaires[0];
  EXPECT_EQ(l1.name, "L1");
  EXPECT_EQ(scene.layers[static_cast<std::size_t>(l1.layer)].name, "downlights");
  EXPECT_EQ(l1.position, Vec3(2, 1.5, 2.75));
  EXPECT_EQ(l1.aim, Vec3(0, 0, -1));  // normalised
  EXPECT_EQ(l1.spin_deg, 30.0);
  ASSERT_TRUE(l1.lumens.has_value());
  EXPECT_EQ(*l1.lumens, 3000.0);
  EXPECT_EQ(l1.photometry_source, "isotropic");
  EXPECT_EQ(l1.photometry.candela, isotropic_photometry(100).candela);
  const Luminaire& l2 = scene.luminaires[1];
  EXPECT_EQ(scene.layers[static_cast<std::size_t>(l2.layer)].name, "luminaires");  // default
  EXPECT_NEAR((l2.aim - Vec3(0.6, 0, -0.8)).norm(), 0.0, 1e-15);  // one division of exact values
  EXPECT_FALSE(l2.lumens.has_value());
  EXPECT_EQ(l2.photometry.candela, lambertian_photometry(50).candela);
  // Default spectrum: equal energy, one grey band → factor 1.
  EXPECT_EQ(l2.spectrum_name, "E");
  EXPECT_EQ(l2.spectrum, named_source_spectrum("E", {555}, {1}));
}

TEST(LuminaireScene, NamedAndCustomSpectraAreNormalisedPerBand) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({
    "spectrum": {"bands_nm": [460, 550, 610]},
    "luminaires": [
      {"name": "A", "photometry": {"type": "isotropic", "candela": 1}, "position": [0,0,0], "spectrum": "A"},
      {"name": "C", "photometry": {"type": "isotropic", "candela": 1}, "position": [0,0,0],
       "spectrum": [1, 2, 3]}
    ]
  })");
  const std::vector<double>& w = scene.spectrum.photopic_weights;
  const Luminaire& a = scene.luminaires.at(0);
  EXPECT_EQ(a.spectrum_name, "A");
  EXPECT_EQ(a.spectrum, named_source_spectrum("A", scene.spectrum.bands_nm, w));
  const Luminaire& c = scene.luminaires.at(1);
  EXPECT_EQ(c.spectrum_name, "custom");
  ASSERT_EQ(c.spectrum.size(), 3u);
  // Normalised so that Σ w_b s_b = 1 and the ratios are kept.
  EXPECT_NEAR(std::inner_product(w.begin(), w.end(), c.spectrum.begin(), 0.0), 1.0, 1e-12);
  EXPECT_NEAR(c.spectrum[2] / c.spectrum[0], 3.0, 1e-12);
}

TEST(LuminaireScene, IesFileIsLoadedRelativeToTheScene) {
  SceneDir dir;
  dir.write("ies/downlight.ies", kDownlightIes);
  const Scene scene = dir.parse(R"({
    "luminaires": [{"name": "L1", "photometry": "ies/downlight.ies", "position": [0, 0, 3]}]
  })");
  const Luminaire& l = scene.luminaires.at(0);
  EXPECT_EQ(l.photometry_source, "ies/downlight.ies");
  EXPECT_EQ(l.photometry.gamma_deg, (std::vector<double>{0, 45, 90}));
  ASSERT_FALSE(l.photometry.candela.empty());
  EXPECT_EQ(l.photometry.at(0, 0), 100.0);
}

TEST(SkyScene, NamedTypesSunByAnglesOrPositionAndLayers) {
  SceneDir dir;
  const char* const templ = R"({
    "luminaires": [{"name": "L", "photometry": {"type": "isotropic", "candela": 1}, "position": [0,0,0]}],
    "sky": {"type": TYPE, "diffuse_horizontal_lux": 10000, SUN "ground_reflectance": 0.3}
  })";
  const auto scene_with = [&](const std::string& type, const std::string& sun) {
    std::string text = templ;
    text.replace(text.find("TYPE"), 4, type);
    text.replace(text.find("SUN"), 3, sun);
    return dir.parse(text);
  };
  const std::vector<std::pair<std::string, int>> types = {{"\"cie-overcast\"", 1},
                                                          {"\"cie-clear\"", 12},
                                                          {"\"overcast-1955\"", -1},
                                                          {"\"uniform\"", 0},
                                                          {"7", 7},
                                                          {"15", 15}};
  for (const auto& [text, type] : types) EXPECT_EQ(scene_with(text, "").sky->type, type) << text;

  const Scene by_angles = scene_with(
      "12", R"("sun": {"altitude_deg": 10, "azimuth_deg": 180, "direct_normal_lux": 60000},)");
  ASSERT_TRUE(by_angles.sky && by_angles.sky->sun);
  EXPECT_FALSE(by_angles.sky->sun->by_position);
  EXPECT_EQ(by_angles.sky->sun->altitude_deg, 10.0);
  EXPECT_EQ(by_angles.sky->sun->azimuth_deg, 180.0);
  EXPECT_EQ(by_angles.sky->sun->direct_normal_lux, 60000.0);
  EXPECT_EQ(by_angles.sky->ground_reflectance, 0.3);
  EXPECT_EQ(by_angles.sky->type_name, "12");
  // Layers: luminaires first, then sky and sun.
  ASSERT_EQ(by_angles.layers.size(), 3u);
  EXPECT_EQ(by_angles.layers[1].name, "sky");
  EXPECT_EQ(by_angles.layers[2].name, "sun");

  const Scene by_position =
      scene_with("\"cie-clear\"", R"("sun": {"latitude": 48.85, "longitude": 2.35,
      "utc_offset_h": 2, "datetime": "2024-02-29T13:30", "direct_normal_lux": 50000},)");
  const SunSpec& sun = *by_position.sky->sun;
  EXPECT_TRUE(sun.by_position);
  EXPECT_EQ(sun.latitude_deg, 48.85);
  EXPECT_EQ(sun.longitude_deg, 2.35);
  EXPECT_EQ(sun.utc_offset_h, 2.0);
  EXPECT_EQ(sun.datetime, "2024-02-29T13:30");  // 2024 is a leap year
}

TEST(SkyScene, CustomLayerNames) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({"sky": {"diffuse_horizontal_lux": 0,
    "layers": {"sky": "daylight", "sun": "beam"}}})");
  EXPECT_EQ(scene.sky->type, 1);  // omitted type: CIE overcast
  EXPECT_EQ(scene.sky->sky_layer, "daylight");
  EXPECT_EQ(scene.sky->sun_layer, "beam");
  EXPECT_EQ(scene.find_layer("daylight"), 0);
  EXPECT_EQ(scene.find_layer("beam"), 1);
}

TEST(GridSolverScene, EveryKeyIsRead) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({
    "grids": [{"name": "workplane", "origin": [0.5, 0.5, 0.85], "u": [3, 0, 0], "v": [0, 2, 0],
               "nu": 31, "nv": 21.0, "normal": [0, 0, 5]}],
    "solver": {"method": "hr", "relative_error": 0.02, "max_samples_per_patch": 40,
               "min_sample_distance": 0.05, "convergence": 0.001, "max_iterations": 500,
               "threads": 2, "seed": 4294967295}
  })");
  ASSERT_EQ(scene.grids.size(), 1u);
  const GridSpec& g = scene.grids[0];
  EXPECT_EQ(g.name, "workplane");
  EXPECT_EQ(g.origin, Vec3(0.5, 0.5, 0.85));
  EXPECT_EQ(g.u, Vec3(3, 0, 0));
  EXPECT_EQ(g.v, Vec3(0, 2, 0));
  EXPECT_EQ(g.nu, 31);
  EXPECT_EQ(g.nv, 21);  // 21.0 is an integer
  EXPECT_EQ(g.normal, Vec3(0, 0, 1));
  const SolverSettings& s = scene.solver;
  EXPECT_EQ(s.method, "hr");
  EXPECT_EQ(s.relative_error, 0.02);
  EXPECT_EQ(s.max_samples_per_patch, 40);
  EXPECT_EQ(s.min_sample_distance, 0.05);
  EXPECT_EQ(s.convergence, 0.001);
  EXPECT_EQ(s.max_iterations, 500);
  EXPECT_EQ(s.threads, 2);
  EXPECT_EQ(s.seed, 4294967295u);
}

TEST(GridSolverScene, OmittedSolverKeepsDefaults) {
  SceneDir dir;
  const Scene scene = dir.parse(R"({"solver": {}})");
  const SolverSettings defaults;
  EXPECT_EQ(scene.solver.method, defaults.method);
  EXPECT_EQ(scene.solver.relative_error, defaults.relative_error);
  EXPECT_EQ(scene.solver.max_iterations, defaults.max_iterations);
}

TEST(ChangeScene, EveryOpIsValidatedAndFilled) {
  SceneDir dir;
  dir.write("chair.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n");
  const SceneFile file = dir.parse_file(R"({
    "spectrum": {"bands_nm": [460, 550, 610]},
    "materials": {"white": {"reflectance": 0.8}, "red": {"reflectance": [0.05, 0.08, 0.6]}},
    "geometry": [
      {"polygon": [[0,0,0],[4,0,0],[4,3,0],[0,3,0]], "layer": "walls", "material": "white"},
      {"obj": "chair.obj", "layer": "chairs", "material": "red"}
    ],
    "luminaires": [{"name": "L1", "layer": "downlights",
                    "photometry": {"type": "isotropic", "candela": 100}, "position": [2, 1.5, 2.75]}],
    "sky": {"type": 12, "diffuse_horizontal_lux": 10000,
            "sun": {"altitude_deg": 10, "azimuth_deg": 180, "direct_normal_lux": 60000}},
    "changes": [
      {"op": "set_reflectance", "layer": "walls", "value": 0.5},
      {"op": "scale_flux", "layer": "downlights", "factor": 0.5},
      {"op": "set_spectrum", "luminaire": "L1", "spectrum": "D65"},
      {"op": "set_photometry", "luminaire": "L1", "photometry": {"type": "lambertian", "candela": 200}},
      {"op": "aim", "luminaire": "L1", "aim": [0, 3, -4]},
      {"op": "set_sun", "altitude_deg": 3},
      {"op": "remove", "layer": "chairs"},
      {"op": "add", "geometry": {"obj": "chair.obj", "layer": "chairs2", "material": "red"}},
      {"op": "move", "layer": "chairs2", "translate": [0.5, 0, 0]},
      {"op": "set_sky", "type": "cie-overcast", "diffuse_horizontal_lux": 5000},
      {"op": "lumens", "luminaire": "L1", "lumens": 2000}
    ]
  })");
  const Scene& scene = file.scene;
  const std::vector<Change>& c = file.changes;
  ASSERT_EQ(c.size(), 11u);
  const std::vector<std::string_view> ops = {
      "set_reflectance", "scale_flux", "set_spectrum", "set_photometry", "aim",   "set_sun",
      "remove",          "add",        "move",         "set_sky",        "lumens"};
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_EQ(op_name(c[i].op), ops[i]) << i;
  const auto& reflectance = std::get<SetReflectance>(c[0].op);
  EXPECT_EQ(reflectance.layer, "walls");
  EXPECT_EQ(reflectance.reflectance, (std::vector<double>{0.5, 0.5, 0.5}));  // per band
  EXPECT_EQ(c[0].json_path, "/changes/0");
  EXPECT_EQ(c[0].raw_json, R"({"op":"set_reflectance","layer":"walls","value":0.5})");
  EXPECT_EQ(std::get<ScaleFlux>(c[1].op).factor, 0.5);
  const auto& spectrum = std::get<SetSpectrum>(c[2].op);
  EXPECT_EQ(spectrum.luminaire, "L1");
  EXPECT_EQ(spectrum.spectrum_name, "D65");
  EXPECT_EQ(spectrum.band_factors,
            named_source_spectrum("D65", scene.spectrum.bands_nm, scene.spectrum.photopic_weights));
  const auto& photometry = std::get<SetPhotometry>(c[3].op);
  ASSERT_TRUE(photometry.photometry.has_value());
  EXPECT_EQ(photometry.photometry->candela, lambertian_photometry(200).candela);
  EXPECT_EQ(photometry.source, "lambertian");
  EXPECT_EQ(std::get<Aim>(c[4].op).aim, Vec3(0, 0.6, -0.8));
  // set_sun changes the altitude only; the rest is the scene's sun.
  const SunSpec& sun = std::get<SetSun>(c[5].op).sun;
  EXPECT_EQ(sun.altitude_deg, 3.0);
  EXPECT_EQ(sun.azimuth_deg, 180.0);
  EXPECT_EQ(sun.direct_normal_lux, 60000.0);
  EXPECT_EQ(std::get<RemoveLayer>(c[6].op).layer, "chairs");
  EXPECT_EQ(std::get<AddSurfaces>(c[7].op).layer, "chairs2");
  EXPECT_EQ(std::get<MoveLayer>(c[8].op).translate_m, Vec3(0.5, 0, 0));
  EXPECT_EQ(std::get<MoveLayer>(c[8].op).rotate_deg, Vec3(0, 0, 0));
  const SkySpec& sky = std::get<SetSky>(c[9].op).sky;
  EXPECT_EQ(sky.type, 1);
  EXPECT_EQ(sky.diffuse_horizontal_lux, 5000.0);
  ASSERT_TRUE(sky.sun.has_value());
  EXPECT_EQ(sky.sun->altitude_deg, 3.0);  // after the set_sun
  EXPECT_EQ(std::get<SetLumens>(c[10].op).lumens_lm, 2000.0);
  // Added geometry is not part of the initial scene.
  EXPECT_EQ(scene.find_layer("chairs2"), -1);
  EXPECT_EQ(scene.surfaces.size(), 2u);
}

}  // namespace
}  // namespace imrad
