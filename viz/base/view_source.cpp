#include "viz/base/view_source.hpp"

#include <string>

#include "io/input_error.hpp"
#include "io/output/output_layout.hpp"
#include "viz/base/pvd_reader.hpp"

namespace imrad {
namespace {

namespace fs = std::filesystem;

bool is_file(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::vector<fs::path> step_paths(const fs::path& pvd) {
  std::vector<fs::path> paths;
  for (const PvdStep& step : read_pvd(pvd)) paths.push_back(pvd.parent_path() / step.file);
  return paths;
}

// The output folder a .vtm belongs to: its own folder, or the one above steps/.
fs::path output_folder_of(const fs::path& vtm) {
  const fs::path dir = vtm.parent_path();
  if (!is_file(OutputLayout(dir).interaction_meshes()) &&
      dir.filename() == OutputLayout::kStepsFolder) {
    return dir.parent_path();
  }
  return dir;
}

void pick_step(ViewSource& source, int step, const fs::path& pvd) {
  const int count = static_cast<int>(source.steps.size());
  if (step < 0 || step >= count) {
    throw InputError("--step " + std::to_string(step) + ": " + pvd.string() + " has " +
                     std::to_string(count) + " step" + (count == 1 ? "" : "s") +
                     (count > 0 ? " (0.." + std::to_string(count - 1) + ")" : ""));
  }
  source.step = step;
  source.result_vtm = source.steps[static_cast<std::size_t>(step)];
  if (!is_file(source.result_vtm)) {
    throw InputError(pvd.string() + ": step " + std::to_string(step) + " names " +
                     source.result_vtm.string() + ", which does not exist");
  }
}

}  // namespace

ViewSource resolve_view_source(const fs::path& input, std::optional<int> step) {
  ViewSource source;
  std::error_code ec;
  fs::path out_dir;
  if (fs::is_directory(input, ec)) {
    out_dir = input;
    const OutputLayout layout(input);
    const fs::path pvd = layout.series();
    if (is_file(pvd)) source.steps = step_paths(pvd);
    if (step) {
      if (!is_file(pvd)) throw InputError(input.string() + ": --step needs solve.pvd, not found");
      pick_step(source, *step, pvd);
    } else {
      source.result_vtm = layout.result();
      if (!is_file(source.result_vtm)) {
        throw InputError(input.string() + ": no result.vtm (expected an imrad output folder)");
      }
    }
  } else if (!is_file(input)) {
    throw InputError(input.string() + ": no such file or folder");
  } else if (input.extension() == ".pvd") {
    out_dir = input.parent_path();
    source.steps = step_paths(input);
    const int count = static_cast<int>(source.steps.size());
    pick_step(source, step.value_or(count - 1), input);
  } else if (input.extension() == ".vtm") {
    if (step) throw InputError("--step needs an output folder or a .pvd, not " + input.string());
    source.result_vtm = input;
    out_dir = output_folder_of(input);
  } else {
    throw InputError(input.string() + ": expected an output folder, a .vtm or a .pvd");
  }
  if (is_file(OutputLayout(out_dir).interaction_meshes())) {
    source.interaction_vtm = OutputLayout(out_dir).interaction_meshes();
  }
  return source;
}

}  // namespace imrad
