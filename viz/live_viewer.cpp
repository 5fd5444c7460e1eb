#include "viz/live_viewer.hpp"

#include <stdlib.h>

#include <iostream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "io/input_error.hpp"
#include "viz/base/array_choice.hpp"
#include "viz/base/colour_map.hpp"
#include "viz/base/live_session.hpp"
#include "viz/internal/display_check.hpp"
#include "viz/internal/live_controls.hpp"
#include "viz/internal/screenshot.hpp"
#include "viz/internal/view_scene.hpp"
#include "viz/internal/viewer_window.hpp"

namespace imrad {
namespace {

// The private folder the live results pass through on their way into VTK, removed at the end.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "imrad-live-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot create a temporary folder in " +
                               std::filesystem::temp_directory_path().string());
    }
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

int run_live_viewer(const ViewOptions& options, std::unique_ptr<ImState> state,
                    const ShootingOptions& shooting) {
  if (options.width < 16 || options.height < 16 || options.width > 16384 ||
      options.height > 16384) {
    throw InputError("--size " + std::to_string(options.width) + "x" +
                     std::to_string(options.height) + ": expected 16..16384 pixels each way");
  }
  if (options.step) throw InputError("--step: a live view shows the state as it is now");
  const ScratchFolder scratch;
  LiveSession session(std::move(state), shooting);
  std::uint64_t generation = 0;
  std::optional<MultiBlockResult> first = session.take_result(generation);
  if (!first) throw std::logic_error("live session without a first result");
  auto file = std::make_unique<viz::MultiblockFile>(
      viz::live_multiblock(*first, scratch.path() / "live.vtm"));
  first.reset();
  const std::string name = options.input.string();
  viz::SceneSettings settings;
  settings.color = choose_color_array(file->catalog, options.array, options.layer, name);
  settings.log_scale = options.log_scale.value_or(log_scale_suits(file->stats(settings.color)));
  settings.wireframe = options.wireframe;

  if (const std::optional<std::string> problem = viz::rendering_unavailable()) {
    std::cerr << *problem << "\n";
    return 1;
  }
  viz::ViewScene scene(*file, viz::block_meshes(*file), settings);
  std::cout << "imrad view --live: " << name << ": " << scene.describe_color();
  if (options.wireframe) std::cout << "; lines: result cells";
  std::cout << "\nlive controls:";
  const std::vector<LiveControl>& controls = session.controls();
  for (std::size_t i = 0; i < controls.size(); ++i) {
    std::cout << (i == 0 ? " " : ", ") << controls[i].label << " "
              << live_value_text(controls[i], controls[i].initial);
  }
  if (controls.empty()) std::cout << " none (no sun, luminaire or surface layer)";
  std::cout << std::endl;

  if (options.screenshot) {
    return viz::write_screenshot_and_report(scene, options.camera, options.width, options.height,
                                            *options.screenshot);
  }

  viz::LiveControls live(session, scene, file, generation, scratch.path());
  viz::WindowSetup setup;
  setup.camera = options.camera;
  setup.width = options.width;
  setup.height = options.height;
  setup.arrays = colorable_arrays(file->catalog);
  setup.title = options.input.filename().string() + " (live)";
  viz::run_window(scene, setup, &live);
  if (session.busy()) std::cerr << "imrad view: waiting for the running change to finish\n";
  return 0;
}

}  // namespace imrad
