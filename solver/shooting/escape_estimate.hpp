#pragma once
// How much of a source's flux leaves the scene without meeting any surface, by rays that meet
// nothing: deterministic (fixed stratified directions), exactly zero in a closed scene.
#include <cstdint>

#include "solver/kernels/luminaire_kernel.hpp"
#include "solver/raycast/ray_caster.hpp"
#include "solver/shooting/emitter_tree.hpp"

namespace imrad {

struct EscapeEstimate {
  double escaped_lm = 0.0;
  std::uint64_t rays = 0;
};

// A surface: rays in cosine-weighted directions from each leaf of its emitter tree, weighted
// by the leaf's flux.
EscapeEstimate estimate_escape(const EmitterSurfaceTree& tree, const RayCaster& rays,
                               double ray_epsilon_m, double ray_far_m, int rays_per_leaf);

// A luminaire: rays from its position in `rays_per_axis`² directions of equal solid angle
// (stratified in cos γ and C of its frame), weighted by the candela there; the escaped share of
// that weight times the distribution's flux.
EscapeEstimate estimate_escape(const PointLuminaire& luminaire, const RayCaster& rays,
                               double ray_epsilon_m, double ray_far_m, int rays_per_axis);

}  // namespace imrad
