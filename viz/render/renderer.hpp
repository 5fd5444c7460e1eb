#pragma once
// `imrad render`: a luminance picture (cd/m², or lux for E arrays) of a solved output as an
// OpenEXR float image, and optionally a false-colour PNG with a scalar bar. No VTK types; the
// apps layer fills RenderOptions from the command line.
#include <filesystem>
#include <optional>
#include <string>

#include "viz/base/camera_preset.hpp"
#include "viz/base/color_range.hpp"

namespace imrad {

struct RenderOptions {
  std::filesystem::path input;  // an output folder, a .vtm or a .pvd
  std::filesystem::path exr;    // the image to write
  std::optional<std::filesystem::path> false_colour_png;
  std::optional<std::string> array;  // default L_cd_m2
  std::optional<bool> log_scale;     // of the false colours only; none: log above 100:1
  std::optional<ColorRange> range;   // of the false colours; default the picture's own
  bool cull_back_faces = true;       // rays pass through back faces (see luminance_image.hpp)
  int width = 1600, height = 1000;
  CameraSpec camera;
  std::optional<int> step;  // index into solve.pvd; default result.vtm (the last state)
  bool quiet = false;
};

// Exit status: 0 done, 1 an image cannot be written. Bad input (files, array, step, size,
// range) throws InputError.
int run_renderer(const RenderOptions& options);

}  // namespace imrad
