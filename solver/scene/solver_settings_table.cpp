#include "solver/scene/solver_settings_table.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace imrad {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SettingRange open(double lo, double hi) {
  return {lo, hi, false, false};
}
SettingRange at_least(double lo) {
  return {lo, kInf, true, true};
}
SettingRange above(double lo) {
  return {lo, kInf, false, true};
}

std::string number_text(double x) {
  std::ostringstream out;
  out << std::setprecision(15) << x;
  return out.str();
}

std::string range_text(const SettingRange& r, bool integer) {
  const auto n = [&](double x) {
    if (x == static_cast<double>(std::numeric_limits<unsigned>::max()))
      return std::string("2³² − 1");
    return number_text(x);
  };
  std::string kind = integer ? "integer " : "";
  if (std::isinf(r.hi)) return kind + (r.lo_inclusive ? "≥ " : "> ") + n(r.lo);
  return kind + (r.lo_inclusive ? "[" : "(") + n(r.lo) + ", " + n(r.hi) +
         (r.hi_inclusive ? "]" : ")");
}

}  // namespace

std::string describe_setting_range(const SettingRange& range) {
  if (std::isinf(range.hi)) return (range.lo_inclusive ? "≥ " : "> ") + number_text(range.lo);
  return "in " + std::string(range.lo_inclusive ? "[" : "(") + number_text(range.lo) + ", " +
         number_text(range.hi) + (range.hi_inclusive ? "]" : ")");
}

bool SettingRange::contains(double x) const {
  return (lo_inclusive ? x >= lo : x > lo) && (hi_inclusive ? x <= hi : x < hi);
}

std::string SolverSettingInfo::value_text(const SolverSettings& settings) const {
  return std::visit(
      [&](auto member_pointer) {
        const auto& value = settings.*member_pointer;
        if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>)
          return "\"" + value + "\"";
        else
          return number_text(static_cast<double>(value));
      },
      member);
}

const std::vector<SolverSettingInfo>& solver_setting_table() {
  static const std::vector<SolverSettingInfo> table = {
      {"method",
       "--method",
       "",
       "im (interaction meshes) or hr (hierarchical radiosity)",
       &SolverSettings::method,
       {"im", "hr"},
       {},
       true},
      {"hr_criterion",
       "--hr-criterion",
       "",
       "HR refinement: bf (HSA 1991's B·F oracle) or illuminance (the seed paper's variant)",
       &SolverSettings::hr_criterion,
       {"bf", "illuminance"},
       {},
       false},
      {"relative_error",
       "--relative-error",
       "",
       "refinement threshold: the illuminance over a patch is linear to this fraction",
       &SolverSettings::relative_error,
       {},
       open(0.0, 1.0),
       true},
      {"max_samples_per_patch",
       "",
       "",
       "extra sample points of a patch at most (one per (2d)² of its area, d = "
       "min_sample_distance)",
       &SolverSettings::max_samples_per_patch,
       {},
       at_least(1.0),
       true},
      {"min_sample_distance",
       "",
       "m",
       "sample points lie at least this far apart; patches whose longest edge is shorter do not "
       "split",
       &SolverSettings::min_sample_distance,
       {},
       above(0.0),
       true},
      {"convergence",
       "--convergence",
       "",
       "stop when the unshot residue / source flux is below",
       &SolverSettings::convergence,
       {},
       open(0.0, 1.0),
       true},
      {"max_iterations",
       "",
       "",
       "shots at most",
       &SolverSettings::max_iterations,
       {},
       at_least(1.0),
       true},
      {"discontinuity_meshing",
       "--discontinuity-meshing",
       "",
       "point luminaires' and the sun's meshes also split along their shadow and penumbra "
       "lines (on) or by the linear criterion alone (off)",
       &SolverSettings::discontinuity_meshing,
       {"on", "off"},
       {},
       true},
      {"threads",
       "--threads",
       "",
       "worker threads, 0 = all cores",
       &SolverSettings::threads,
       {},
       at_least(0.0),
       true},
      {"seed",
       "",
       "",
       "seed of the path-traced reference's random sequences",
       &SolverSettings::seed,
       {},
       SettingRange{0.0, static_cast<double>(std::numeric_limits<unsigned>::max()), true, true},
       true},
  };
  return table;
}

const SolverSettingInfo* find_solver_setting(std::string_view key) {
  for (const SolverSettingInfo& s : solver_setting_table())
    if (s.key == key) return &s;
  return nullptr;
}

std::string solver_settings_markdown() {
  const SolverSettings defaults;
  std::ostringstream out;
  out << "| key | default | values | unit | option | what it sets |\n";
  out << "| --- | --- | --- | --- | --- | --- |\n";
  for (const SolverSettingInfo& s : solver_setting_table()) {
    out << "| `" << s.key << "` | `" << s.value_text(defaults) << "` | ";
    if (s.is_text()) {
      for (std::size_t i = 0; i < s.choices.size(); ++i)
        out << (i ? ", " : "") << '`' << s.choices[i] << '`';
    } else {
      out << range_text(s.range, s.is_integer());
    }
    out << " | " << s.unit << " | ";
    if (!s.cli.empty()) out << '`' << s.cli << '`';
    out << " | " << s.description << " |\n";
  }
  return out.str();
}

}  // namespace imrad
