// Fuzz target: a solved state file (`imrad change STATE`), read back against its scene and,
// when it loads, saved again. The seed is solved here at start-up for a small scene kept at
// a fixed path, so that inputs saved as regressions name a scene every machine has.
#include "io/scene/scene_loader.hpp"
#include "io/state/state_file.hpp"
#include "solver/shooting/shooting.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace {

const char* const kScene = R"({
  "name": "fuzz_state",
  "materials": {"grey": {"reflectance": 0.5}, "white": {"reflectance": 0.7}},
  "geometry": [
    {"polygon": [[-2,-2,0],[2,-2,0],[2,2,0],[-2,2,0]], "layer": "floor", "material": "grey"},
    {"polygon": [[-0.5,-0.5,1],[-0.5,0.5,1],[0.5,0.5,1],[0.5,-0.5,1]], "layer": "occluder",
     "material": "white"}
  ],
  "luminaires": [{"name": "bulb", "layer": "bulb",
                  "photometry": {"type": "isotropic", "candela": 1000}, "position": [0, 0, 2]}],
  "sky": {"type": 12, "diffuse_horizontal_lux": 2000,
          "sun": {"altitude_deg": 40, "azimuth_deg": 200, "direct_normal_lux": 5000}},
  "solver": {"relative_error": 0.2, "min_sample_distance": 0.5}
})";

const std::filesystem::path kSceneFolder = "/tmp/imrad_fuzz_state_scene";

}  // namespace

// Writes the scene and, in seed/, its solved state: the corpus folder ctest passes.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::filesystem::create_directories(kSceneFolder / "seed");
  imrad::fuzz::write_file(kSceneFolder / "scene.json", kScene);
  const imrad::Scene scene = imrad::load_scene(kSceneFolder / "scene.json");
  imrad::ImState state(scene, scene.solver);
  const imrad::ShootingOptions options;
  imrad::solve(state, options);
  imrad::save_state(kSceneFolder / "seed" / "solved.state", state, options, {});
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path folder = imrad::fuzz::scratch_folder("state");
  const auto input = folder / "input.state";
  imrad::fuzz::write_file(input, imrad::fuzz::as_text(data, size));
  imrad::fuzz::expect_input_error_only([&] {
    const imrad::LoadedState loaded = imrad::load_state(input);
    imrad::save_state(folder / "again.state", *loaded.state, loaded.options, loaded.changes);
  });
  return 0;
}
