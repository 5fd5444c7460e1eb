#pragma once
// The output folder of SPEC.md §4: time steps and solve.pvd as the solve goes, then
// result.vtm, interaction_meshes.vtm and the grids. Every file is written atomically.
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "io/output/pvd_writer.hpp"
#include "solver/results_builder.hpp"
#include "solver/shooting/solver_state.hpp"

namespace imrad {

class OutputFolder {
 public:
  explicit OutputFolder(std::filesystem::path dir);
  void write_step(const SolverState& state);
  void write_final(SolverState& state);

 private:
  // The result blocks of the state as it stands (rebuilt only after more iterations or a
  // change): the last step and result.vtm are the same state, and HR's blocks gather through
  // its links.
  const MultiBlockResult& result_of(const SolverState& state);

  std::filesystem::path dir_;
  std::vector<PvdStep> steps_;
  std::optional<MultiBlockResult> last_result_;
  std::pair<int, std::size_t> last_key_{-1, 0};  // (iterations, changes) it was built at
};

}  // namespace imrad
