#pragma once
// Which files `imrad view` reads for an input that names an output folder, a .vtm or a .pvd
// (SPEC.md §4 layout). Only paths here; the VTK reading is in viz/internal/.
#include <filesystem>
#include <optional>
#include <vector>

namespace imrad {

struct ViewSource {
  std::filesystem::path result_vtm;          // the multiblock that is coloured
  std::filesystem::path interaction_vtm;     // interaction_meshes.vtm, empty when absent
  std::vector<std::filesystem::path> steps;  // the time steps of solve.pvd, when found
  int step = -1;                             // index of result_vtm in steps, -1 = result.vtm
};

// step: a 0-based index into solve.pvd's steps; without it an output folder shows result.vtm
// and a .pvd its last step. Throws InputError naming the missing file or the bad step.
ViewSource resolve_view_source(const std::filesystem::path& input, std::optional<int> step);

}  // namespace imrad
