#include "apps/view_command.hpp"

#include <tbb/global_control.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "apps/commands.hpp"
#include "apps/progress_printer.hpp"
#include "apps/size_option.hpp"
#include "io/input_error.hpp"
#include "io/scene/scene_loader.hpp"
#include "solver/shooting/im_state.hpp"
#include "solver/shooting/shooting.hpp"
#include "viz/base/camera_preset.hpp"
#include "viz/live_viewer.hpp"
#include "viz/viewer.hpp"

namespace imrad {
namespace {

// A fresh folder under the temporary directory, removed with everything in it at the end.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "imrad-view-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot create a temporary folder in " +
                               std::filesystem::temp_directory_path().string());
    }
    path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

ViewOptions view_options(const ViewArgs& args, const std::filesystem::path& input) {
  ViewOptions options;
  options.input = input;
  options.array = args.array;
  options.layer = args.layer;
  options.wireframe = args.wireframe;
  if (args.log_scale || args.linear_scale) options.log_scale = args.log_scale;
  if (args.screenshot) options.screenshot = *args.screenshot;
  parse_size_option(args.size, options.width, options.height);
  options.camera = parse_camera_spec(args.camera);
  options.step = args.step;
  return options;
}

// imrad view SCENE.json --live: solved here (as imrad solve, with the scene's changes) into a
// state the viewer keeps and changes; nothing is written but the viewer's scratch files.
int view_live(const ViewArgs& args) {
  if (args.step)
    throw InputError("--step: a live view shows the state as it is now");  // before solving
  const SceneFile file = load_scene_file(args.input);
  const Scene& scene = file.scene;
  const SolverSettings& settings = scene.solver;
  if (settings.method != "im") {
    throw InputError(args.input +
                     ": --live needs solver.method \"im\" (dynamic changes work on "
                     "interaction meshes), not \"" +
                     settings.method + "\"");
  }
  std::unique_ptr<tbb::global_control> threads;
  if (settings.threads > 0) {
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(settings.threads));
  }
  std::cerr << "imrad view: solving " << args.input << " in memory (--live)\n";
  auto state = std::make_unique<ImState>(scene, settings);
  ShootingOptions options;
  {
    ProgressPrinter printer(false);
    options.progress = printer.callback();
    solve(*state, options);
    const std::string failure = apply_changes(*state, file.changes, options, printer, nullptr);
    if (!failure.empty()) {
      std::cerr << "imrad: solver failure: " << failure << "\n";
      return 1;
    }
  }
  options.progress = nullptr;  // live changes report in the window
  return run_live_viewer(view_options(args, args.input), std::move(state), options);
}

// imrad view SCENE.json: solves the scene (progress on stderr) into a temporary folder, views
// it, and removes the folder.
int view_scene_file(const ViewArgs& args) {
  const std::filesystem::path scene(args.input);
  if (!std::filesystem::is_regular_file(scene))
    throw InputError(args.input + ": no such scene file");
  view_options(args, scene);  // bad --size or --camera: exit 2 before solving
  if (const std::optional<std::string> problem = viewer_unavailable()) {
    std::cerr << *problem << "\n";  // nothing to show the result on: do not solve for nothing
    return 1;
  }
  if (args.live) return view_live(args);
  const TemporaryFolder folder;
  std::cerr << "imrad view: solving " << args.input << " into " << folder.path().string()
            << " (removed afterwards; imrad solve -o OUTDIR keeps a result)\n";
  SolveArgs solve;
  solve.scene = args.input;
  solve.out_dir = (folder.path() / "out").string();
  if (const int status = run_solve(solve); status != 0) return status;
  return run_viewer(view_options(args, folder.path() / "out"));
}

}  // namespace

int run_view(const ViewArgs& args) {
  if (args.live && std::filesystem::path(args.input).extension() != ".json") {
    throw InputError("--live: " + args.input +
                     ": expected a SCENE.json (the viewer solves it and "
                     "keeps the state to change)");
  }
  if (std::filesystem::path(args.input).extension() == ".json") return view_scene_file(args);
  return run_viewer(view_options(args, args.input));
}

}  // namespace imrad
