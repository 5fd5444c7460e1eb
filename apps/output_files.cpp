#include "apps/output_files.hpp"

#include <sys/stat.h>

#include <chrono>
#include <system_error>

#include "io/output/atomic_file.hpp"
#include "io/output/table_writer.hpp"
#include "io/output/write_failure.hpp"
#include "io/vtk/exr_writer.hpp"
#include "io/vtk/vtk_writer.hpp"
#include "solver/results/grid_results.hpp"
#include "solver/results/results_builder.hpp"

namespace imrad {

namespace {

// viz/paraview/open_in_paraview.py (apps/CMakeLists.txt makes it a string literal).
constexpr const char* kParaViewScript =
#include "apps/paraview_script.inc"
    ;

// Device and inode of a folder; (0, 0) when it does not exist.
std::pair<unsigned long, unsigned long> folder_id(const std::filesystem::path& dir) {
  struct stat info {};
  if (::stat(dir.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) return {0, 0};
  return {static_cast<unsigned long>(info.st_dev), static_cast<unsigned long>(info.st_ino)};
}

}  // namespace

OutputFolder::OutputFolder(std::filesystem::path dir) : layout_(std::move(dir)) {
  std::filesystem::create_directories(layout_.steps_dir());
  folder_id_ = folder_id(layout_.dir());
}

void OutputFolder::check_folder() const {
  if (folder_id(layout_.dir()) != folder_id_)
    throw write_failure(layout_.dir(), std::make_error_code(std::errc::no_such_file_or_directory));
}

const MultiBlockResult& OutputFolder::result_of(const ImState& state) {
  const std::pair<int, std::size_t> key{state.stats().iterations, state.stats().changes.size()};
  if (!last_result_ || key != last_key_) {
    last_result_ = build_result(state);
    last_key_ = key;
  }
  return *last_result_;
}

void OutputFolder::write_step(const ImState& state) {
  // Named and timed by step number (a change may add no iteration); the iteration is in the
  // step's field data.
  const std::string name = OutputLayout::step_name(steps_.size());
  check_folder();
  write_vtm(result_of(state), layout_.dir() / name);
  steps_.push_back(PvdStep{static_cast<double>(steps_.size()), name});
  // Rewritten after each step: an interrupted run leaves the last complete step listed.
  write_pvd(steps_, layout_.series());
}

void OutputFolder::write_final(ImState& state) {
  check_folder();
  write_vtm(result_of(state), layout_.result());
  write_vtm(build_interaction_mesh_result(state), layout_.interaction_meshes());
  write_text_atomically(layout_.paraview_script(), kParaViewScript);
  if (state.prepared().scene().grids.empty()) return;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<GridResult> grids = evaluate_grids(state);
  state.stats().wall_s["grids"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_vtm(grid_multiblock(state, grids), layout_.grids());
  // Daylight factor (SPEC §4): 100 × E / E_h of the unobstructed overcast sky.
  const double df_reference_lux = daylight_factor_reference_lux(state.prepared());
  const bool daylight_factor = df_reference_lux > 0.0;
  for (const GridResult& g : grids) {
    PointTable table;
    table.columns = {"x", "y", "z", "nx", "ny", "nz", "E_total"};
    for (const std::string& n : g.values.layer_names) table.columns.push_back("E_" + n);
    if (daylight_factor) table.columns.push_back("DF_percent");
    std::vector<std::pair<std::string, std::vector<float>>> channels;
    channels.emplace_back("E_total", std::vector<float>());
    for (const std::string& n : g.values.layer_names)
      channels.emplace_back("E_" + n, std::vector<float>());
    for (std::size_t i = 0; i < g.points.size(); ++i) {
      const ProbePoint& p = g.points[i];
      std::vector<double> row = {p.position.x(), p.position.y(), p.position.z(),       p.normal.x(),
                                 p.normal.y(),   p.normal.z(),   g.values.total_lux[i]};
      row.insert(row.end(), g.values.lux[i].begin(), g.values.lux[i].end());
      if (daylight_factor) row.push_back(100.0 * g.values.total_lux[i] / df_reference_lux);
      table.rows.push_back(std::move(row));
      channels[0].second.push_back(static_cast<float>(g.values.total_lux[i]));
      for (std::size_t k = 0; k < g.values.layer_names.size(); ++k)
        channels[k + 1].second.push_back(static_cast<float>(g.values.lux[i][k]));
    }
    write_csv(table, layout_.grid_csv(g.name));
    write_exr(layout_.grid_exr(g.name), g.nu, g.nv, channels);
  }
}

}  // namespace imrad
