// The "grids" and "solver" sections.
#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <string_view>
#include <type_traits>
#include <variant>

#include "io/scene/scene_sections.hpp"
#include "solver/scene/solver_settings_table.hpp"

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

// Every key of the solver settings table (solver/scene/solver_settings_table.hpp), checked
// against its choices or range.
SolverSettings parse_solver(const JsonRef& node) {
  std::vector<std::string_view> keys;
  for (const SolverSettingInfo& info : solver_setting_table()) keys.push_back(info.key);
  node.check_keys(keys);
  SolverSettings settings;
  for (const SolverSettingInfo& info : solver_setting_table()) {
    const auto value = node.find(info.key);
    if (!value) continue;
    const Range range{info.range.lo, info.range.hi, info.range.lo_inclusive,
                      info.range.hi_inclusive};
    std::visit(
        [&](auto member) {
          using T = std::decay_t<decltype(settings.*member)>;
          if constexpr (std::is_same_v<T, std::string>) {
            const std::string text = value->is_string() ? value->string() : std::string();
            if (std::find(info.choices.begin(), info.choices.end(), text) == info.choices.end()) {
              std::string expected;
              for (std::size_t i = 0; i < info.choices.size(); ++i) {
                expected.append(i == 0 ? "" : i + 1 == info.choices.size() ? " or " : ", ");
                expected.append(1, '"').append(info.choices[i]).append(1, '"');
              }
              value->fail_expected(expected);
            }
            settings.*member = text;
          } else if constexpr (std::is_same_v<T, double>) {
            settings.*member = value->number(range);
          } else if constexpr (std::is_same_v<T, int>) {
            settings.*member = value->int_value(range);
          } else {
            settings.*member = static_cast<T>(value->integer(range));
          }
        },
        info.member);
  }
  return settings;
}

}  // namespace imrad::scene_io
