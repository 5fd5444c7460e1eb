#pragma once
// Builds IM(E,R) by the paper's refinement criterion (§2.2): a patch is split across its
// longest edge until, at every extra sample point on it, the computed illuminance and the one
// interpolated linearly from the patch vertices agree within the relative threshold.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "solver/mesh/candidate_samples.hpp"
#include "solver/mesh/discontinuity_line.hpp"
#include "solver/mesh/interaction_mesh.hpp"

namespace imrad {

// The emitting layer's illuminance at points of one receiver, per band: out[i × bands + b].
class PointIlluminance {
 public:
  virtual ~PointIlluminance() = default;
  virtual int band_count() const = 0;
  virtual void evaluate(std::span<const Vec3> points, std::span<double> out) = 0;
};

struct RefinementSettings {
  double relative_error = 0.01;
  int max_samples_per_patch = 80;
  double min_sample_distance_m = 0.10;
  // Penumbra refinement, for the direct light of area sources: every patch is also tested at
  // the midpoint of its longest edge and at its centroid, and patches split down to
  // min_sample_distance / 2^fine_levels. A penumbra bends within a spacing or two, between
  // the spaced samples, and one sample that happens to agree would close a patch across it.
  // 0: off (the paper's criterion as it is).
  int fine_levels = 0;
  static constexpr int kAreaSourceFineLevels = 1;
  // Differences below this fraction of the root's brightest value count as agreement, so
  // near-black regions are not refined for noise-level relative errors.
  double dark_fraction = 1e-3;
  // Differences below relative_error × this count as agreement too: a shot of a change
  // (signed, crossing zero) is refined to the absolute accuracy of the mesh it is added to.
  double absolute_floor_lux = 0.0;
  int max_depth = 40;
  // Vertices are evaluated this far inside their patch: the illuminance on a surface is the
  // limit from its inside, which differs from the value on its boundary line where another
  // surface meets it (a wall lit by the floor it stands on).
  double vertex_inset_m = 1e-5;
  std::vector<double> photopic_weights = {1.0};  // per computed band, sum 1
};

struct MeshBuildCounters {
  std::uint64_t evaluations = 0;  // vertices and samples computed
  std::uint64_t sample_points = 0;
  std::uint64_t nodes = 0;
};

InteractionMesh build_interaction_mesh(const std::vector<Polygon>& pieces, const Vec3& normal,
                                       PointIlluminance& source, const RefinementSettings& settings,
                                       MeshBuildCounters& counters,
                                       const DiscontinuityLines* lines = nullptr);

// Rebuilds IM(E,R) after a change that left its illuminance unchanged wherever `unchanged`
// accepts a patch polygon (a shaft test: the change cannot be seen from there). Such a node of
// `old` is copied with its subtree, values and flux corrections; the rest is built as
// build_interaction_mesh builds it, whose sample points and splits depend on the geometry
// only, so the result is the mesh a full build gives (up to a dark floor taken from a root
// whose brightest value moved). `old` must be a mesh of the same pieces and normal. The
// copied nodes' sample points are not counted again in sample_points(). (Tried: old values
// for the samples of re-sampled ancestors outside the change; 7% fewer evaluations in the
// test, not worth an approximation.)
InteractionMesh rebuild_interaction_mesh(const InteractionMesh& old,
                                         const std::vector<Polygon>& pieces, const Vec3& normal,
                                         PointIlluminance& source,
                                         const RefinementSettings& settings,
                                         MeshBuildCounters& counters,
                                         const std::function<bool(const Polygon&)>& unchanged,
                                         const DiscontinuityLines* lines = nullptr);

}  // namespace imrad
