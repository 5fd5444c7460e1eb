#pragma once
// `imrad view`: shows a solved output (SPEC.md §3-4) coloured by one array, interactively or
// as an off-screen PNG. No VTK types here; the apps layer fills ViewOptions from the command
// line.
#include <filesystem>
#include <optional>
#include <string>

#include "viz/base/camera_preset.hpp"

namespace imrad {

struct ViewOptions {
  std::filesystem::path input;       // an output folder, a .vtm or a .pvd
  std::optional<std::string> array;  // default E_<layer> with --layer, else E_total
  std::optional<std::string> layer;  // colour by E_<layer>; its interaction mesh for lines
  bool wireframe = false;            // draw the mesh lines (interaction mesh of layer, or cells)
  std::optional<bool> log_scale;     // none: log when the values span over 100:1
  std::optional<std::filesystem::path> screenshot;  // render off screen to this PNG
  int width = 1600, height = 1000;
  CameraSpec camera;
  std::optional<int> step;  // index into solve.pvd; default result.vtm (the last state)
};

// Exit status: 0 done, 1 nothing can be rendered here (no X display) or the PNG cannot be
// written. Bad input (files, array or layer names, step) throws InputError.
int run_viewer(const ViewOptions& options);

// Empty when a window or a screenshot can be rendered here, else the one line saying why not
// and what to do (no X display: run under xvfb-run). For callers that would otherwise do
// long work first (imrad view SCENE.json solves the scene).
std::optional<std::string> viewer_unavailable();

}  // namespace imrad
