#pragma once
// Links of hierarchical radiosity (HSA 1991 §3): a receiver node gathers B_p · F_qp · V_qp from
// each source node it is linked to, and the irradiance of each layer's point-like sources
// (luminaires, sky, sun) from a source link holding that irradiance.
#include <cstdint>
#include <vector>

#include "solver/hr/hr_hierarchy.hpp"
#include "solver/raycast/ray_caster.hpp"

namespace imrad {

struct HrLink {
  std::int32_t receiver = -1;
  std::int32_t source = -1;
  float form_factor = 0.0f;  // unoccluded F_qp, Lambert's point factor averaged over the receiver
  float visibility = 0.0f;   // fraction of the shadow rays between them that got through
  // max |F_i − F| over the receiver's quadrature points and vertices pulled 5% in: a big
  // receiver near its source sees it far better from a corner than from its centroid (the
  // illuminance oracle's term).
  float form_factor_spread = 0.0f;
};

struct HrSourceLink {
  std::int32_t receiver = -1;
  std::int32_t layer = -1;
  // Per band, lux: the mean over the receiver's sample points; and the photometric spread of
  // those samples (max |E_i − mean|), what the illuminance oracle compares.
  std::vector<float> irradiance;
  float spread_lux = 0.0f;
};

// How links are judged (HSA's "oracle").
enum class HrCriterion {
  bf,  // surface links: B_p · F_qp > ε · E_ref (HSA 1991); point sources: spread > ε E_ref
  illuminance  // every link: the irradiance it carries varies over the receiver by > ε · E_ref
};

struct HrSettings {
  HrCriterion criterion = HrCriterion::bf;
  double epsilon = 0.01;      // relative to E_ref (the scene's mean source illuminance)
  double min_area_m2 = 0.01;  // nodes smaller than this are not split (A_ε; see hr_settings_from)
  int max_depth = 30;
  int visibility_rays = 4;    // shadow rays per surface link
  double convergence = 0.01;  // Σ A |ΔB| / Φ_sources of one gather sweep
  int max_sweeps = 500;
  int max_refinement_passes = 8;
};

// Sample points of a node for its link estimates: the centroid and the vertices pulled halfway
// towards it (never on an edge shared with a neighbour or a wall).
std::vector<Vec3> hr_sample_points(const HrNode& node);

// Sample points of a node for a source link, with area weights summing to 1: the centroids of
// an m × m split of each centroid-fan triangle, m chosen so sub-triangles are at most
// `spacing_m` across (1..4), and the vertices pulled 5% in with weight 0. Sources through openings
// (the sun on a wall) light part of a large patch; five points can all miss the lit part, a
// stratified set finds it.
struct WeightedPoints {
  std::vector<Vec3> points;
  std::vector<double> weights;
};
WeightedPoints hr_source_sample_points(const HrNode& node, double spacing_m);

// F (unoccluded, averaged over the receiver) and V (shadow rays between paired sample points)
// of a link from `source` to `receiver`; F = 0 when they do not face each other.
void evaluate_surface_link(const HrNode& receiver, const Vec3& receiver_normal,
                           const HrNode& source, const Vec3& source_normal, const RayCaster& rays,
                           double ray_epsilon_m, int visibility_rays, HrLink& link);

}  // namespace imrad
