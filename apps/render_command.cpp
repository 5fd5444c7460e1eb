// `imrad render`: the command-line side of viz/render/.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "apps/commands.hpp"
#include "apps/size_option.hpp"
#include "io/input_error.hpp"
#include "viz/base/camera_preset.hpp"
#include "viz/render/renderer.hpp"

namespace imrad {
namespace {

// "LO,HI" → a colour range (checked against the scale by run_renderer).
ColorRange parse_range(const std::string& text) {
  const std::size_t comma = text.find(',');
  const auto number = [&](const std::string& part) {
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
      throw InputError("--range '" + text + "': expected LO,HI (two numbers)");
    }
    return value;
  };
  if (comma == std::string::npos) throw InputError("--range '" + text + "': expected LO,HI");
  return {number(text.substr(0, comma)), number(text.substr(comma + 1))};
}

}  // namespace

int run_render(const RenderArgs& args) {
  if (std::filesystem::path(args.input).extension() == ".json") {
    std::cerr << "imrad render: give an output folder; solve the scene first with imrad solve\n";
    return 2;
  }
  RenderOptions options;
  options.input = args.input;
  options.exr = args.out_exr;
  if (options.exr.extension() != ".exr") {
    throw InputError("-o " + args.out_exr + ": expected an OpenEXR file name ending in .exr");
  }
  if (args.false_colour) {
    options.false_colour_png = *args.false_colour;
    if (options.false_colour_png->extension() != ".png") {
      throw InputError("--false-colour " + *args.false_colour + ": expected a .png file name");
    }
  }
  options.array = args.array;
  if (args.log_scale || args.linear_scale) options.log_scale = args.log_scale;
  if (args.range) options.range = parse_range(*args.range);
  options.cull_back_faces = args.cull_back_faces;
  parse_size_option(args.size, options.width, options.height);
  options.camera = parse_camera_spec(args.camera);
  options.step = args.step;
  options.quiet = args.quiet;
  return run_renderer(options);
}

}  // namespace imrad
