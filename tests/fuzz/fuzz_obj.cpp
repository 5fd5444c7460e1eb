// Fuzz target: an OBJ file as a scene references it, through to the scene's surfaces (faces
// made planar or split, degenerate ones skipped, layers from g/o, materials from usemtl and
// the .mtl next to it).
#include "io/scene/scene_loader.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace {

const char* const kScene = R"({
  "materials": {"white": {"reflectance": 0.7}},
  "geometry": [{"obj": "fuzz.obj", "material": "white"}],
  "luminaires": [{"name": "bulb", "photometry": {"type": "isotropic", "candela": 100},
                  "position": [0.5, 0.5, 0.5]}]
})";

const char* const kMtl = "newmtl wood\nKd 0.2 0.4 0.6\nnewmtl white\nKd 0.5 0.5 0.5\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path folder = [] {
    const auto f = imrad::fuzz::scratch_folder("obj");
    imrad::fuzz::write_file(f / "fuzz.mtl", kMtl);
    return f;
  }();
  imrad::fuzz::write_file(folder / "fuzz.obj", imrad::fuzz::as_text(data, size));
  imrad::fuzz::expect_input_error_only(
      [&] { imrad::parse_scene_file(kScene, "fuzz.json", folder); });
  return 0;
}
