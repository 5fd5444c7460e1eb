#pragma once
// A surface as an emitter for one shot: the union of its interaction meshes turned into a
// tree of patches, each with its mean exitance M = ρ E + M_emitted (per band). It exists for
// the duration of a shot only (paper §2.1: the emitter's subdivision is left out afterwards).
#include <cstdint>
#include <vector>

#include "solver/geometry/polygon.hpp"
#include "solver/mesh/interaction_mesh.hpp"

namespace imrad {

struct EmitterTreeNode {
  Polygon polygon;
  Vec3 centroid;
  double diameter_m = 0.0;
  double area_m2 = 0.0;
  std::vector<double> exitance_bands;  // mean over the node, lm/m² per band
  double exitance_lm_m2 = 0.0;         // photometric
  double abs_exitance_lm_m2 = 0.0;     // mean of Σ_b w_b |M_b|: zero when nothing is sent
  // The least and the largest photometric exitance at the vertices of the node's leaves: how
  // far the node is from uniform, which its mean exitance ignores.
  double min_exitance_lm_m2 = 0.0;
  double max_exitance_lm_m2 = 0.0;
  std::int32_t first_child = -1;
  // Leaves: the exitance at each vertex (vertex × bands), for near-field gathers that follow
  // its linear variation.
  std::vector<double> vertex_exitance_bands;
};

struct EmitterSurfaceTree {
  int surface_id = -1;
  Vec3 normal = Vec3::UnitZ();
  std::vector<Polygon> pieces;
  std::vector<EmitterTreeNode> nodes;  // roots first
  std::size_t root_count = 0;
  bool luminous = false;         // emits by itself: visibility always by subdivision
  bool signed_exitance = false;  // a change of exitance (delta shot): M may be negative
  double flux_lm = 0.0;          // photometric ∫ M dA
  double abs_flux_lm = 0.0;      // ∫ Σ_b w_b |M_b| dA
  std::vector<double> flux_bands;
};

// `incoming` are IM(·,S) of every layer (nulls allowed); reflectance and emitted exitance
// per band; `weights` the photopic weights of the computed bands.
EmitterSurfaceTree build_emitter_tree(int surface_id, const Vec3& normal,
                                      const std::vector<Polygon>& pieces,
                                      const std::vector<const InteractionMesh*>& incoming,
                                      const std::vector<double>& reflectance,
                                      const std::vector<double>& emitted_exitance,
                                      const std::vector<double>& weights);

// Multiplies every exitance and flux of the tree by `factor`.
void scale_exitance(EmitterSurfaceTree& tree, double factor);

// What the surface sends more (or less) than at its layer's latest shot: M = ρ Σ (IM − RM)
// over the layers, RM(·,S) being what S had when its layer last shot (a delta shot); or its
// positive or negative part (vertex values clamped: the parts add up to the whole exactly).
enum class DeltaPart { whole, positive, negative };
EmitterSurfaceTree build_emitter_delta_tree(int surface_id, const Vec3& normal,
                                            const std::vector<Polygon>& pieces,
                                            const std::vector<const InteractionMesh*>& incoming,
                                            const std::vector<const InteractionMesh*>& residual,
                                            const std::vector<double>& reflectance,
                                            const std::vector<double>& weights,
                                            DeltaPart part = DeltaPart::whole);

}  // namespace imrad
