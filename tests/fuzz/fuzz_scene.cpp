// Fuzz target: a scene file's JSON with the files it references (OBJ, MTL, IES, LDT, points),
// resolved against data/scenes as the data scenes' own references are; then the summary that
// `imrad check` prints.
#include "io/scene/scene_loader.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path scene_folder =
      std::filesystem::path(IMRAD_SOURCE_DIR) / "data" / "scenes";
  imrad::fuzz::expect_input_error_only([&] {
    const imrad::SceneFile file =
        imrad::parse_scene_file(imrad::fuzz::as_text(data, size), "fuzz.json", scene_folder);
    imrad::summarize_scene(file.scene, file.changes.size());
  });
  return 0;
}
