#pragma once
// `imrad view` (SPEC.md §3): the command-line side of the viewer in viz/.
#include <optional>
#include <string>

namespace imrad {

struct ViewArgs {
  std::string input;  // OUTDIR, FILE.vtm, FILE.pvd or SCENE.json
  std::optional<std::string> array, layer;
  bool wireframe = false;
  bool log_scale = false, linear_scale = false;  // neither: log above 100:1
  std::optional<std::string> screenshot;
  std::string size = "1600x1000";  // WxH in pixels
  std::string camera = "fit";      // fit|top|front|iso|pos=x,y,z:target=x,y,z[:up=..][:fov=..]
  std::optional<int> step;
  bool live = false;  // SCENE.json solved in memory, changed live in the window
};

// Returns the exit status; InputError (bad names, files, --size, --camera) escapes to main.
int run_view(const ViewArgs& args);

}  // namespace imrad
