#include "viz/render/renderer.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "io/input_error.hpp"
#include "io/vtk/exr_writer.hpp"
#include "viz/base/array_units.hpp"
#include "viz/base/colour_map.hpp"
#include "viz/base/view_source.hpp"
#include "viz/render/false_colour.hpp"
#include "viz/render/luminance_image.hpp"
#include "viz/render/pinhole_camera.hpp"
#include "viz/render/render_surfaces.hpp"

namespace imrad {
namespace {

std::string percent(std::size_t part, std::size_t whole) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%",
                whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole));
  return text;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

void check_options(const RenderOptions& options) {
  if (options.width < 16 || options.height < 16 || options.width > 16384 ||
      options.height > 16384) {
    throw InputError("--size " + std::to_string(options.width) + "x" +
                     std::to_string(options.height) + ": expected 16..16384 pixels each way");
  }
  if (options.range) {
    const ColorRange& r = *options.range;
    if (!(std::isfinite(r.lo) && std::isfinite(r.hi) && r.lo < r.hi)) {
      throw InputError("--range " + number(r.lo) + "," + number(r.hi) +
                       ": expected LO,HI with LO < HI");
    }
    if (options.log_scale.value_or(false) && !(r.lo > 0.0)) {
      throw InputError("--range " + number(r.lo) + "," + number(r.hi) +
                       ": a log scale needs LO > 0");
    }
  }
}

// The EXR: the array in a channel of its own name, and R = G = B = it so that any viewer shows
// the picture as grey.
ExrChannels exr_channels(const LuminanceImage& image, const std::string& array_name) {
  ExrChannels channels{{array_name, image.values}};
  for (const char* rgb : {"R", "G", "B"}) {
    if (array_name != rgb) channels.emplace_back(rgb, image.values);
  }
  return channels;
}

}  // namespace

int run_renderer(const RenderOptions& options) {
  check_options(options);
  const ViewSource source = resolve_view_source(options.input, options.step);
  const RenderInput input = load_render_input(source.result_vtm, options.array);
  if (input.surfaces.size() == 0) {
    throw InputError(input.file + ": no surfaces to render (every block is empty)");
  }
  const double aspect = static_cast<double>(options.width) / static_cast<double>(options.height);
  const CameraPose pose = place_camera(options.camera, input.surfaces.bounds, aspect);
  const PinholeCamera camera(pose, options.width, options.height);
  RenderSettings settings;
  settings.cull_back_faces = options.cull_back_faces;
  const LuminanceImage image = render_luminance(input.surfaces, camera, settings);

  const std::string& array_name = input.array.name;
  try {
    write_exr(options.exr, image.width, image.height, exr_channels(image, array_name));
  } catch (const std::exception& e) {
    std::cerr << "imrad render: cannot write " << options.exr.string() << ": " << e.what() << "\n";
    return 1;
  }
  // Log when asked, or by default by the picture's values (colour_map.hpp); a range given with
  // LO ≤ 0 cannot be log.
  const bool log_scale = options.log_scale.value_or(log_scale_suits(surface_value_stats(image)) &&
                                                    (!options.range || options.range->lo > 0.0));
  const ColorRange range = options.range.value_or(false_colour_range(image, log_scale));
  if (options.false_colour_png) {
    FalseColourSettings colours;
    colours.array_name = array_name;
    colours.log_scale = log_scale;
    colours.range = range;
    try {
      write_false_colour_png(image, colours, *options.false_colour_png);
    } catch (const std::exception& e) {
      std::cerr << "imrad render: cannot write " << options.false_colour_png->string() << ": "
                << e.what() << "\n";
      return 1;
    }
  }

  if (!options.quiet) {
    const std::size_t pixels = image.values.size();
    std::cout << "imrad render: " << input.file
              << (source.step >= 0 ? " (step " + std::to_string(source.step) + ")" : "") << ": "
              << scalar_bar_title(array_name, false) << "; surface "
              << percent(image.count(PixelKind::surface), pixels) << ", back faces "
              << percent(image.count(PixelKind::back_face), pixels) << ", sky (no hit) "
              << percent(image.count(PixelKind::miss), pixels);
    if (const std::size_t lacking = image.count(PixelKind::no_array); lacking > 0) {
      std::cout << ", without " << array_name << " " << percent(lacking, pixels);
    }
    if (const ValueStats seen = surface_value_stats(image); !seen.empty()) {
      std::cout << "; values " << number(seen.min) << " .. " << number(seen.max);
    }
    std::cout << "\nimrad render: wrote " << options.exr.string() << " (" << image.width << "x"
              << image.height << ")";
    if (options.false_colour_png) {
      std::cout << " and " << options.false_colour_png->string() << " ("
                << (log_scale ? "log " : "linear ") << number(range.lo) << " .. "
                << number(range.hi) << ")";
    }
    std::cout << "\n";
  }
  return 0;
}

}  // namespace imrad
