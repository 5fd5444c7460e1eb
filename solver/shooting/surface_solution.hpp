#pragma once
// The light on the receivers when it is held by something other than the interaction meshes:
// the hierarchical-radiosity baseline (solver/hr). Set on an ImState, it makes the state's
// emitter sets, probes, grids and result blocks come from that solution, so both methods share
// one gather, one writer and one set of output files.
#include <memory>
#include <vector>

#include "solver/results.hpp"
#include "solver/shooting/emitter_tree.hpp"

namespace imrad {

class PreparedScene;
struct Stats;

class SurfaceSolution {
 public:
  virtual ~SurfaceSolution() = default;
  // Surface `surface` as an emitter with its converged exitance ρE + M; null if it sends nothing.
  virtual std::shared_ptr<const EmitterSurfaceTree> emitter_tree(int surface) const = 0;
  // Layers that light at least one receiver, in layer order.
  virtual std::vector<int> emitting_layers() const = 0;
  // result.vtm and interaction_meshes.vtm for this method.
  virtual MultiBlockResult result_blocks(const PreparedScene& scene, const Stats& stats) const = 0;
  virtual MultiBlockResult mesh_blocks(const PreparedScene& scene, const Stats& stats) const = 0;
};

}  // namespace imrad
