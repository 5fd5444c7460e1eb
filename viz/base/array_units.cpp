#include "viz/base/array_units.hpp"

namespace imrad {

std::string array_unit(const std::string& array_name) {
  if (array_name.starts_with("E_")) return "lux";
  if (array_name == "L_cd_m2") return "cd/m\u00b2";
  if (array_name == "area_m2") return "m\u00b2";
  if (array_name == "residue_lm") return "lm";
  return "";
}

std::string scalar_bar_title(const std::string& array_name, bool log_scale) {
  const std::string unit = array_unit(array_name);
  std::string title = unit.empty() ? array_name : array_name + " [" + unit + "]";
  if (log_scale) title += " (log)";
  return title;
}

}  // namespace imrad
