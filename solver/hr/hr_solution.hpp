#pragma once
// A solved HR state as the SurfaceSolution the writers, probes and grids read: leaves of the
// hierarchy (HR is piecewise constant; at the vertices of the result blocks the direct light is
// the leaves' values averaged around the vertex, the classical Gouraud display, and the light of
// surface links is gathered at the vertex through the same links, hr_vertex_gather.hpp),
// per-layer irradiance from the links of each layer, and the link receivers of each layer as
// "its mesh".
#include "solver/hr/hr_solver.hpp"
#include "solver/shooting/surface_solution.hpp"
#include "solver/stats.hpp"

namespace imrad {

class HrSolution final : public SurfaceSolution {
 public:
  HrSolution(const PreparedScene& scene, HrSolveResult result);

  std::shared_ptr<const EmitterSurfaceTree> emitter_tree(int surface) const override;
  std::vector<int> emitting_layers() const override { return emitting_layers_; }
  MultiBlockResult result_blocks(const PreparedScene& scene, const Stats& stats) const override;
  MultiBlockResult mesh_blocks(const PreparedScene& scene, const Stats& stats) const override;

  const HrSolveResult& data() const { return data_; }
  // patches, links, memory by structure, per-layer link counts.
  void fill_stats(Stats& stats) const;

 private:
  // Irradiance per band at every node from the source links of `layer` alone, pushed down.
  std::vector<double> layer_direct_irradiance(int layer) const;
  int source_layer(const HrLink& link) const;

  const PreparedScene& scene_;
  HrSolveResult data_;
  std::vector<int> emitting_layers_;
};

}  // namespace imrad
