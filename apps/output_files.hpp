#pragma once
// The output folder of SPEC.md §4: time steps and solve.pvd as the solve goes, then
// result.vtm, interaction_meshes.vtm and the grids. Every file is written atomically.
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "io/output/output_layout.hpp"
#include "io/output/pvd_writer.hpp"
#include "solver/results/results_builder.hpp"
#include "solver/shooting/im_state.hpp"

namespace imrad {

class OutputFolder {
 public:
  explicit OutputFolder(std::filesystem::path dir);
  void write_step(const ImState& state);
  void write_final(ImState& state);

 private:
  // The result blocks of the state as it stands (rebuilt only after more iterations or a
  // change): the last step and result.vtm are the same state, and HR's blocks gather through
  // its links.
  const MultiBlockResult& result_of(const ImState& state);
  // The folder made at the start, still there: one deleted (and made again by no one or by
  // another program) during the run is a write error, not a place to go on writing.
  void check_folder() const;

  OutputLayout layout_;
  std::pair<unsigned long, unsigned long> folder_id_{0, 0};  // device and inode
  std::vector<PvdStep> steps_;
  std::optional<MultiBlockResult> last_result_;
  std::pair<int, std::size_t> last_key_{-1, 0};  // (iterations, changes) it was built at
};

}  // namespace imrad
