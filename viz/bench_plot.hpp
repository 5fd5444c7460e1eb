#pragma once
// The benchmark's figure (imrad bench): run time against error, log–log, one curve per
// method, drawn with VTK's chart classes and written as a PNG.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace imrad {

struct PlotCurve {
  std::string name;          // legend entry
  std::vector<double> x, y;  // positive values (log axes); points in drawing order
};

struct PlotSpec {
  std::string title, x_title, y_title;
  std::vector<PlotCurve> curves;
  int width = 1200, height = 800;
};

// Empty when the plot can be drawn here, else one line saying why not (no X server for this
// VTK build) and how to get one.
std::optional<std::string> plot_unavailable();

// Writes the chart atomically; throws std::runtime_error when VTK fails.
void write_log_log_plot(const PlotSpec& spec, const std::filesystem::path& png_path);

}  // namespace imrad
