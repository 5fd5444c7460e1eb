#pragma once
// Units of the arrays imrad writes (SPEC.md §4) and the scalar bar titles built from them.
#include <string>

namespace imrad {

// "lux" for E_*, "cd/m²" for L_cd_m2, "m²" for area_m2, "lm" for residue_lm, "" for counts
// and ids (depth, samples, surface_id, layer_id) and names imrad does not write.
std::string array_unit(const std::string& array_name);

// "E_total [lux]", "depth", and " (log)" appended for a log scale.
std::string scalar_bar_title(const std::string& array_name, bool log_scale);

}  // namespace imrad
