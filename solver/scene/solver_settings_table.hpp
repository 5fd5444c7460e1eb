#pragma once
// The one table of solver settings (the scene's "solver" block). The scene keys and their
// checks (io), the command-line overrides (apps), the state file's fields (io/state) and the
// settings table of docs/user/scene-format.md are all made from it, so they cannot drift.
#include <limits>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "solver/scene/scene.hpp"

namespace imrad {

struct SettingRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_inclusive = true;
  bool hi_inclusive = true;
  bool contains(double x) const;
};
// "in (0, 1)", "≥ 1", "> 0".
std::string describe_setting_range(const SettingRange& range);

struct SolverSettingInfo {
  std::string_view key;          // in the scene's "solver" block
  std::string_view cli;          // the override of solve, probe and bench; empty: none
  std::string_view unit;         // "" or "m"
  std::string_view description;  // one line, for --help and the docs
  std::variant<std::string SolverSettings::*, double SolverSettings::*, int SolverSettings::*,
               unsigned SolverSettings::*>
      member;
  std::vector<std::string_view> choices;  // for text settings
  SettingRange range;                     // for numbers
  bool in_state = true;                   // kept in state files (format 7's fields, in order)

  bool is_text() const { return member.index() == 0; }
  bool is_integer() const { return member.index() >= 2; }
  // The value of `settings` as the scene would write it ("0.01", "\"im\"").
  std::string value_text(const SolverSettings& settings) const;
};

// In the order of the scene keys (and of the state's fields, those with in_state).
const std::vector<SolverSettingInfo>& solver_setting_table();
const SolverSettingInfo* find_solver_setting(std::string_view key);
// The settings table of docs/user/scene-format.md (Markdown), made from the table and the
// defaults of SolverSettings.
std::string solver_settings_markdown();

}  // namespace imrad
