#include "apps/view_command.hpp"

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
#include "io/input_error.hpp"
#include "viz/camera_preset.hpp"
#include "viz/viewer.hpp"

namespace imrad {
namespace {

// "1600x1000" → width, height.
void parse_size(const std::string& text, int& width, int& height) {
  const std::size_t x = text.find_first_of("xX");
  const auto number = [&](const std::string& part) {
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(part.c_str(), &end, 10);
    if (part.empty() || *end != '\0' || errno == ERANGE || value < 16 || value > 16384) {
      throw InputError("--size '" + text + "': expected WxH, each 16..16384 pixels");
    }
    return static_cast<int>(value);
  };
  if (x == std::string::npos) throw InputError("--size '" + text + "': expected WxH");
  width = number(text.substr(0, x));
  height = number(text.substr(x + 1));
}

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
  options.log_scale = args.log_scale;
  if (args.screenshot) options.screenshot = *args.screenshot;
  parse_size(args.size, options.width, options.height);
  options.camera = parse_camera_spec(args.camera);
  options.step = args.step;
  return options;
}

// imrad view SCENE.json: solves the scene (progress on stderr) into a temporary folder, views
// it, and removes the folder.
int view_scene_file(const ViewArgs& args) {
  const std::filesystem::path scene(args.input);
  if (!std::filesystem::is_regular_file(scene)) throw InputError(args.input + ": no such scene file");
  view_options(args, scene);  // bad --size or --camera: exit 2 before solving
  if (const std::optional<std::string> problem = viewer_unavailable()) {
    std::cerr << *problem << "\n";  // nothing to show the result on: do not solve for nothing
    return 1;
  }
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
  if (std::filesystem::path(args.input).extension() == ".json") return view_scene_file(args);
  return run_viewer(view_options(args, args.input));
}

}  // namespace imrad
