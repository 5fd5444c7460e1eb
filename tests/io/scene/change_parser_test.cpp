// parse_change (`imrad change --op`): a change given on its own is parsed and validated as the
// next entry of the scene's "changes" after the earlier ones, with messages naming "--op".
#include <gtest/gtest.h>

#include <sstream>
#include <type_traits>

#include "io/scene/change_parser.hpp"
#include "tests/io/scene/scene_test_support.hpp"

namespace imrad {
namespace {

using test::expect_one_line_with;
using test::input_error_of;
using test::SceneDir;

const char* kScene = R"({
  "materials": {"white": {"reflectance": 0.8}},
  "geometry": [
    {"polygon": [[0,0,0],[4,0,0],[4,3,0],[0,3,0]], "layer": "walls", "material": "white"},
    {"polygon": [[1,1,0.7],[2,1,0.7],[2,2,0.7],[1,2,0.7]], "layer": "table", "material": "white"}
  ],
  "luminaires": [{"name": "L1", "layer": "downlights",
                  "photometry": {"type": "isotropic", "candela": 100}, "position": [2, 1.5, 2.75]}],
  "sky": {"type": 12, "diffuse_horizontal_lux": 10000,
          "sun": {"altitude_deg": 10, "azimuth_deg": 180, "direct_normal_lux": 60000}})";

const char* kChanges = R"(,
  "changes": [
    {"op": "set_reflectance", "layer": "walls", "value": 0.5},
    {"op": "scale_flux", "layer": "downlights", "factor": 0.5},
    {"op": "set_photometry", "luminaire": "L1", "photometry": {"type": "lambertian", "candela": 200}},
    {"op": "aim", "luminaire": "L1", "aim": [0, 3, -4]},
    {"op": "set_sun", "altitude_deg": 3},
    {"op": "remove", "layer": "table"},
    {"op": "set_sky", "type": "cie-overcast", "diffuse_horizontal_lux": 5000},
    {"op": "set_sun", "azimuth_deg": 90},
    {"op": "lumens", "luminaire": "L1", "lumens": 2000}
  ]})";

// Every field of a change that parsing sets, as text, so two changes compare in one line.
std::string describe(const Change& change) {
  std::ostringstream out;
  out << op_name(change.op);
  const auto numbers = [&](const std::vector<double>& v) {
    for (double x : v) out << ' ' << x;
  };
  std::visit(
      [&](const auto& op) {
        using T = std::decay_t<decltype(op)>;
        if constexpr (requires { op.layer; }) out << " layer " << op.layer;
        if constexpr (requires { op.luminaire; }) out << " luminaire " << op.luminaire;
        if constexpr (std::is_same_v<T, SetReflectance>) numbers(op.reflectance);
        if constexpr (std::is_same_v<T, ScaleFlux>) out << ' ' << op.factor;
        if constexpr (std::is_same_v<T, SetLumens>) out << ' ' << op.lumens_lm;
        if constexpr (std::is_same_v<T, SetSpectrum>) {
          out << ' ' << op.spectrum_name;
          numbers(op.band_factors);
        }
        if constexpr (std::is_same_v<T, SetPhotometry>) {
          out << ' ' << op.source << ' ' << op.photometry.has_value();
          if (op.photometry) numbers(op.photometry->candela);
        }
        if constexpr (std::is_same_v<T, Aim>) out << ' ' << op.aim.transpose();
        if constexpr (std::is_same_v<T, SetSun>)
          out << ' ' << op.sun.altitude_deg << ' ' << op.sun.azimuth_deg;
        if constexpr (std::is_same_v<T, SetSky>) out << ' ' << op.sky.diffuse_horizontal_lux;
        if constexpr (std::is_same_v<T, AddSurfaces>) out << ' ' << op.surfaces.size();
        if constexpr (std::is_same_v<T, MoveLayer>)
          out << ' ' << op.translate_m.transpose() << ' ' << op.rotate_deg.transpose();
      },
      change.op);
  return out.str();
}

TEST(ParseChange, EqualsTheSceneListEntryAfterTheEarlierOnes) {
  SceneDir dir;
  const SceneFile with = dir.parse_file(std::string(kScene) + kChanges);
  const Scene without = dir.parse(std::string(kScene) + "}");
  std::vector<std::string> earlier;
  for (const Change& expected : with.changes) {
    const Change c = parse_change(expected.raw_json, "--op", without, earlier, dir.path());
    EXPECT_EQ(c.json_path, "--op");
    EXPECT_EQ(c.raw_json, expected.raw_json);
    EXPECT_EQ(describe(c), describe(expected));
    earlier.push_back(c.raw_json);
  }
  // The last set_sun kept the altitude of the first one and the sky of set_sky: replayed.
  EXPECT_EQ(std::get<SetSun>(with.changes[7].op).sun.altitude_deg, 3.0);
  EXPECT_EQ(std::get<SetSun>(with.changes[7].op).sun.azimuth_deg, 90.0);
}

TEST(ParseChange, ErrorsNameTheOption) {
  SceneDir dir;
  const Scene scene = dir.parse(std::string(kScene) + "}");
  const auto error = [&](const std::string& json, const std::vector<std::string>& earlier = {}) {
    return input_error_of([&] { parse_change(json, "--op", scene, earlier, dir.path()); });
  };
  EXPECT_EQ(error(R"({"op": "set_reflectance", "layer": "walls", "value": 1})"),
            "--op: /value: expected a number in [0, 1) or an array of 1 number in [0, 1), got 1");
  expect_one_line_with(error(R"({"op": "paint"})"),
                       {"--op: /op: expected one of set_reflectance", "got \"paint\""});
  expect_one_line_with(error(R"({"op": "set_reflectance", "layer": "walls", "value": 0.5)"),
                       {"--op:1:", "invalid JSON"});
  expect_one_line_with(error(R"([1, 2])"), {"--op: expected an object, got [1,2]"});
  expect_one_line_with(error(R"({"op": "aim", "luminaire": "L2", "aim": [0,0,-1]})"),
                       {"--op: /luminaire: no luminaire 'L2'", "L1"});
  // After an earlier removal the layer is gone, as in a scene's list.
  EXPECT_EQ(error(R"({"op": "set_reflectance", "layer": "table", "value": 0.5})",
                  {R"({"op":"remove","layer":"table"})"}),
            "--op: /layer: no layer 'table' at this point (layers: downlights, sky, sun, walls)");
  expect_one_line_with(
      error(R"({"op": "set_photometry", "luminaire": "L1", "photometry": "wide.ies"})"),
      {"--op: /photometry: cannot open 'wide.ies'", dir.path().string()});
}

TEST(ParseChange, EarlierFilesAreNotReadAgainAndPathsResolveAgainstTheSceneFolder) {
  SceneDir dir;
  const Scene scene = dir.parse(std::string(kScene) + "}");
  const std::vector<std::string> earlier = {
      R"({"op":"set_photometry","luminaire":"L1","photometry":"deleted_since.ies"})"};
  const std::filesystem::path scenes = std::filesystem::path(IMRAD_SOURCE_DIR) / "data" / "scenes";
  const Change change = parse_change(
      R"({"op": "set_photometry", "luminaire": "L1", "photometry": "../photometry/wallwasher_asym.ies"})",
      "--op", scene, earlier, scenes);
  const auto& c = std::get<SetPhotometry>(change.op);
  ASSERT_TRUE(c.photometry.has_value());
  EXPECT_GT(c.photometry->candela.size(), 10u);
  EXPECT_EQ(c.source, "../photometry/wallwasher_asym.ies");
}

}  // namespace
}  // namespace imrad
