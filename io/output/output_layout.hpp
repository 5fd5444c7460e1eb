#pragma once
// The files of an output folder (docs/user/outputs.md), named here only: the writers (apps),
// the viewer (viz) and the tests find them through this.
#include <filesystem>
#include <string>

namespace imrad {

class OutputLayout {
 public:
  explicit OutputLayout(std::filesystem::path dir) : dir_(std::move(dir)) {}

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path result() const { return dir_ / "result.vtm"; }
  std::filesystem::path interaction_meshes() const { return dir_ / "interaction_meshes.vtm"; }
  std::filesystem::path grids() const { return dir_ / "grids.vtm"; }
  std::filesystem::path stats() const { return dir_ / "stats.json"; }
  // A ParaView script that opens result.vtm with good defaults (viz/paraview).
  std::filesystem::path paraview_script() const { return dir_ / "open_in_paraview.py"; }
  // The time series of result blocks: one step after the solve and after each change.
  std::filesystem::path series() const { return dir_ / "solve.pvd"; }
  std::filesystem::path steps_dir() const { return dir_ / kStepsFolder; }
  // Step k's file relative to the folder (as the series refers to it).
  static std::string step_name(std::size_t k);
  std::filesystem::path grid_csv(const std::string& grid) const { return dir_ / (grid + ".csv"); }
  std::filesystem::path grid_exr(const std::string& grid) const { return dir_ / (grid + ".exr"); }

  static constexpr const char* kStepsFolder = "steps";

 private:
  std::filesystem::path dir_;
};

}  // namespace imrad
