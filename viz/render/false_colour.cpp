#include "viz/render/false_colour.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "io/output/atomic_file.hpp"
#include "viz/base/array_units.hpp"
#include "viz/base/colour_map.hpp"
#include "viz/base/vtk_errors.hpp"

namespace imrad {
namespace {

using Rgb = std::array<unsigned char, 3>;
constexpr int kColours = 256;  // as the viewer's lookup table
const Rgb kBlack{0, 0, 0};

// The viewer's table (viz/internal/view_scene.cpp): the perceptual map at 256 steps.
const std::vector<Rgb>& colour_table() {
  static const std::vector<Rgb> table = [] {
    std::vector<Rgb> colours(kColours);
    for (int i = 0; i < kColours; ++i) {
      const auto rgb = perceptual_colour((i + 0.5) / kColours);
      for (std::size_t c = 0; c < 3; ++c)
        colours[static_cast<std::size_t>(i)][c] =
            static_cast<unsigned char>(std::lround(255.0 * rgb[c]));
    }
    return colours;
  }();
  return table;
}

// Where a value sits on the scale, 0 (lo) .. 1 (hi), clamped.
double scale_position(double value, const ColorRange& range, bool log_scale) {
  double f = 0.0;
  if (log_scale) {
    if (!(value > 0.0) || !(range.lo > 0.0)) return 0.0;
    f = (std::log10(value) - std::log10(range.lo)) / (std::log10(range.hi) - std::log10(range.lo));
  } else {
    f = (value - range.lo) / (range.hi - range.lo);
  }
  return std::isfinite(f) ? std::clamp(f, 0.0, 1.0) : 0.0;
}

Rgb colour_at(double position) {
  const int index = std::min(kColours - 1, static_cast<int>(position * kColours));
  return colour_table()[static_cast<std::size_t>(index)];
}

// An RGB picture, row 0 at the top.
struct Canvas {
  int width, height;
  std::vector<unsigned char> rgb;
  Canvas(int w, int h)
      : width(w),
        height(h),
        rgb(3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 255) {}
  unsigned char* at(int x, int y) {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x));
  }
  void set(int x, int y, const Rgb& c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    std::copy(c.begin(), c.end(), at(x, y));
  }
  void fill(int x0, int y0, int x1, int y1, const Rgb& c) {  // [x0, x1) × [y0, y1)
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) set(x, y, c);
  }
};

// Black text through VTK's FreeType renderer (no render window, so no X display).
class TextPainter {
 public:
  explicit TextPainter(int font_px) {
    property_->SetFontFamilyToArial();
    property_->SetFontSize(font_px);
    property_->SetColor(0.0, 0.0, 0.0);
    property_->SetJustificationToLeft();
    property_->SetVerticalJustificationToBottom();
  }
  int width(const std::string& text) const { return size(text)[0]; }
  int height() const { return size("0123456789")[1]; }

  // Draws text with its box's left edge at x and its vertical middle at y_middle.
  void draw(Canvas& canvas, const std::string& text, int x, int y_middle) const {
    vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
    vtkNew<vtkImageData> image;
    int dims[2] = {0, 0};
    if (renderer == nullptr ||
        !renderer->RenderString(property_, vtkStdString(text), image, dims, 72)) {
      throw std::runtime_error("cannot draw the legend text '" + text + "'");
    }
    // The text fills [0, dims) of the image from its bottom-left corner (the rest is padding).
    const int top = y_middle - dims[1] / 2;
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i) {
        const auto* px = static_cast<const unsigned char*>(image->GetScalarPointer(i, j, 0));
        const int cx = x + i, cy = top + (dims[1] - 1 - j);
        if (px == nullptr || px[3] == 0 || cx < 0 || cy < 0 || cx >= canvas.width ||
            cy >= canvas.height) {
          continue;
        }
        const double a = px[3] / 255.0;
        unsigned char* out = canvas.at(cx, cy);
        for (int c = 0; c < 3; ++c) {
          out[c] = static_cast<unsigned char>(std::lround((1.0 - a) * out[c] + a * px[c]));
        }
      }
    }
  }

 private:
  std::array<int, 2> size(const std::string& text) const {
    int box[4] = {0, -1, 0, -1};
    vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
    if (renderer == nullptr || !renderer->GetBoundingBox(property_, vtkStdString(text), box, 72)) {
      throw std::runtime_error("cannot measure the legend text '" + text + "'");
    }
    return {box[1] - box[0] + 1, box[3] - box[2] + 1};
  }
  vtkNew<vtkTextProperty> property_;
};

std::string format_label(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

void write_png(const Canvas& canvas, const std::filesystem::path& png_path) {
  vtkNew<vtkImageData> image;
  image->SetDimensions(canvas.width, canvas.height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
  const std::size_t row = 3 * static_cast<std::size_t>(canvas.width);
  for (int y = 0; y < canvas.height; ++y) {  // VTK's row 0 is the bottom one
    std::copy_n(canvas.rgb.data() + static_cast<std::size_t>(y) * row, row,
                pixels + static_cast<std::size_t>(canvas.height - 1 - y) * row);
  }
  write_atomically(png_path, [&](const std::filesystem::path& temp_path) {
    vtkNew<vtkPNGWriter> writer;
    vtkNew<viz::ErrorCollector> errors;
    writer->AddObserver(vtkCommand::ErrorEvent, errors);
    writer->SetFileName(temp_path.string().c_str());
    writer->SetInputData(image);
    writer->Write();
    if (errors->has_error()) throw std::runtime_error(errors->first_error());
  });
}

}  // namespace

ValueStats surface_value_stats(const LuminanceImage& image) {
  ValueStats stats;
  for (std::size_t i = 0; i < image.values.size(); ++i) {
    if (image.kinds[i] == PixelKind::surface) stats.add(static_cast<double>(image.values[i]));
  }
  return stats;
}

ColorRange false_colour_range(const LuminanceImage& image, bool log_scale) {
  return color_range(surface_value_stats(image), log_scale);
}

std::array<unsigned char, 3> false_colour(double value, const ColorRange& range, bool log_scale) {
  return colour_at(scale_position(value, range, log_scale));
}

FalseColourLayout write_false_colour_png(const LuminanceImage& image,
                                         const FalseColourSettings& settings,
                                         const std::filesystem::path& png_path) {
  const ColorRange range = settings.range.value_or(false_colour_range(image, settings.log_scale));
  const std::vector<double> ticks = nice_ticks(range, settings.log_scale);

  // Text scales with the picture so the legend reads the same at any size.
  const int font_px = std::clamp(image.height / 32, 12, 28);
  const TextPainter text(font_px);
  const int line = text.height() + font_px / 4;
  const int margin = font_px;
  const int bar_width = font_px * 3 / 2;
  const int swatch = text.height();

  const std::string unit = array_unit(settings.array_name);
  std::vector<std::string> title{settings.array_name};
  title.push_back((unit.empty() ? std::string() : "[" + unit + "]") +
                  (settings.log_scale ? (unit.empty() ? "log scale" : ", log") : ""));
  if (title.back().empty()) title.pop_back();
  const std::string no_value = "no value";

  int label_width = 0;
  for (const double tick : ticks)
    label_width = std::max(label_width, text.width(format_label(tick)));
  int legend_width = margin + bar_width + font_px / 2 + label_width + margin;
  for (const std::string& t : title)
    legend_width = std::max(legend_width, 2 * margin + text.width(t));
  legend_width = std::max(legend_width, 2 * margin + swatch + font_px / 2 + text.width(no_value));

  const int title_height = static_cast<int>(title.size()) * line;
  const int min_bar_height = 6 * line;
  const int min_height = margin + title_height + line + min_bar_height + line + swatch + margin;
  Canvas canvas(image.width + legend_width, std::max(image.height, min_height));

  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                            static_cast<std::size_t>(x);
      canvas.set(x, y,
                 image.kinds[i] == PixelKind::surface
                     ? false_colour(static_cast<double>(image.values[i]), range, settings.log_scale)
                     : kNoValueRgb);
    }
  }

  const int left = image.width + margin;
  int y = margin;
  for (const std::string& t : title) {
    text.draw(canvas, t, left, y + line / 2);
    y += line;
  }
  const int bar_top = y + line / 2 + font_px / 2;
  const int bar_bottom = canvas.height - margin - swatch - line;  // inclusive
  const int bar_span = std::max(1, bar_bottom - bar_top);
  for (int row = bar_top; row <= bar_bottom; ++row) {
    const Rgb c = colour_at(static_cast<double>(bar_bottom - row) / bar_span);
    canvas.fill(left, row, left + bar_width, row + 1, c);
  }
  // A thin frame, and a tick with its label at every round value.
  canvas.fill(left - 1, bar_top - 1, left + bar_width + 1, bar_top, kBlack);
  canvas.fill(left - 1, bar_bottom + 1, left + bar_width + 1, bar_bottom + 2, kBlack);
  canvas.fill(left - 1, bar_top, left, bar_bottom + 1, kBlack);
  canvas.fill(left + bar_width, bar_top, left + bar_width + 1, bar_bottom + 1, kBlack);
  for (const double tick : ticks) {
    const int row =
        bar_bottom -
        static_cast<int>(std::lround(scale_position(tick, range, settings.log_scale) * bar_span));
    canvas.fill(left + bar_width, row, left + bar_width + font_px / 3, row + 1, kBlack);
    text.draw(canvas, format_label(tick), left + bar_width + font_px / 2, row);
  }
  const int swatch_top = canvas.height - margin - swatch;
  canvas.fill(left, swatch_top, left + swatch, swatch_top + swatch, kNoValueRgb);
  text.draw(canvas, no_value, left + swatch + font_px / 2, swatch_top + swatch / 2);

  write_png(canvas, png_path);
  return {canvas.width, canvas.height};
}

}  // namespace imrad
