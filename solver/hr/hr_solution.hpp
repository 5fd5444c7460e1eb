#pragma once
// A solved HR state as the SurfaceSolution the writers, probes and grids read: leaves of the
// hierarchy with constant radiosity (HR is piecewise constant), per-layer irradiance from the
// links of each layer, and the link receivers of each layer as "its mesh".
#include "solver/hr/hr_solver.hpp"
#include "solver/shooting/surface_solution.hpp"
#include "solver/stats.hpp"

namespace imrad {

class HrSolution final : public SurfaceSolution {
 public:
  HrSolution(const SolverState& state, HrSolveResult result);

  std::shared_ptr<const EmitterSurfaceTree> emitter_tree(int surface) const override;
  std::vector<int> emitting_layers() const override { return emitting_layers_; }
  MultiBlockResult result_blocks(const SolverState& state) const override;
  MultiBlockResult mesh_blocks(const SolverState& state) const override;

  const HrSolveResult& data() const { return data_; }
  // patches, links, memory by structure, per-layer link counts.
  void fill_stats(Stats& stats) const;

 private:
  // Irradiance per band at every node from the links of `layer` alone, pushed to the leaves.
  std::vector<double> layer_irradiance(int layer) const;
  int source_layer(const HrLink& link) const;

  const SolverState& state_;
  HrSolveResult data_;
  std::vector<int> emitting_layers_;
};

}  // namespace imrad
