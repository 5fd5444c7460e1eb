// The "grids" and "solver" sections.
#include <fmt/format.h>

#include <limits>
#include <string_view>

#include "io/scene/scene_sections.hpp"

namespace imrad::scene_io {
namespace {

// A grid's name becomes GRID.csv / GRID.exr: refuse what is not a portable file name.
bool usable_as_file_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  if (name.front() == ' ' || name.back() == ' ' || name.back() == '.') return false;
  constexpr std::string_view kForbidden = "/\\:*?\"<>|";
  for (char c : name) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
    if (kForbidden.find(c) != std::string_view::npos) return false;
  }
  return true;
}

}  // namespace

GridSpec parse_grid(const JsonRef& node) {
  node.check_keys({"name", "origin", "u", "v", "nu", "nv", "normal"});
  GridSpec grid;
  const JsonRef name = node.at("name");
  grid.name = name.nonempty_string();
  if (!usable_as_file_name(grid.name))
    name.fail_expected(
        "a name usable as a file name (no / \\ : * ? \" < > |, control characters, "
        "leading or trailing space or trailing dot)");
  grid.origin = node.at("origin").vec3();
  grid.u = node.at("u").vec3();
  grid.v = node.at("v").vec3();
  // A million points per side is far beyond any lux-meter grid and keeps nu × nv in an int.
  const Range count = Range::closed(1.0, 1.0e6);
  grid.nu = static_cast<int>(node.at("nu").integer(count));
  grid.nv = static_cast<int>(node.at("nv").integer(count));
  if (static_cast<double>(grid.nu) * grid.nv > static_cast<double>(std::numeric_limits<int>::max()))
    node.fail("nu × nv is too large");
  grid.normal = node.at("normal").direction();
  return grid;
}

SolverSettings parse_solver(const JsonRef& node) {
  node.check_keys({"method", "hr_criterion", "relative_error", "max_samples_per_patch", "min_sample_distance",
                   "convergence", "max_iterations", "threads", "seed"});
  SolverSettings settings;
  if (const auto method = node.find("method")) {
    const std::string text = method->is_string() ? method->string() : std::string();
    if (text != "im" && text != "hr") method->fail_expected("\"im\" or \"hr\"");
    settings.method = text;
  }
  if (const auto criterion = node.find("hr_criterion")) {
    const std::string text = criterion->is_string() ? criterion->string() : std::string();
    if (text != "bf" && text != "illuminance") criterion->fail_expected("\"bf\" or \"illuminance\"");
    settings.hr_criterion = text;
  }
  settings.relative_error =
      node.number_or("relative_error", settings.relative_error, Range::open(0.0, 1.0));
  if (const auto n = node.find("max_samples_per_patch"))
    settings.max_samples_per_patch = n->int_value(Range::at_least(1.0));
  settings.min_sample_distance =
      node.number_or("min_sample_distance", settings.min_sample_distance, Range::above(0.0));
  settings.convergence = node.number_or("convergence", settings.convergence, Range::open(0.0, 1.0));
  if (const auto n = node.find("max_iterations"))
    settings.max_iterations = n->int_value(Range::at_least(1.0));
  if (const auto n = node.find("threads")) settings.threads = n->int_value(Range::at_least(0.0));
  if (const auto n = node.find("seed"))
    settings.seed = static_cast<unsigned>(
        n->integer(Range::closed(0.0, static_cast<double>(std::numeric_limits<unsigned>::max()))));
  return settings;
}

}  // namespace imrad::scene_io
