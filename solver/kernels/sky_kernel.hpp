#pragma once
// Direct illuminance from the sky and the sun at a point, with visibility by ray casting.
// Both are deterministic quadratures (no random numbers): results are noise-free and do not
// depend on threads. A ray that leaves the scene sees the sky above the horizon and the ground
// below it (SPEC.md §2 "sky").
#include <cstdint>
#include <span>
#include <vector>

#include "solver/geometry/shaft.hpp"
#include "solver/kernels/portal_opening.hpp"
#include "solver/kernels/sky_view.hpp"
#include "solver/photometry/cie_sky.hpp"
#include "solver/raycast/ray_caster.hpp"

namespace imrad {

struct SkySampling {
  // Without portals the sky model's patches are summed (SkyModel::patches(), fixed in the
  // world, about 1024 above the horizon and as many below): a patch wholly in front of the
  // plane adds n · ∫ L ω dω (exact), one the plane cuts a 4 × 4 Gauss rule of L max(0, cos θ).
  // Each patch is seen or not by one ray (along its mean direction), or with
  // patch_rays_per_side = s > 1 by s × s rays through its sub-cells everywhere.
  int patch_rays_per_side = 1;
  // Then, where rays disagree (sky_patch_sum.hpp): a patch whose ray disagrees with that of a
  // patch sharing an edge lies on a visibility edge (a window's outline) and is split into
  // boundary_split_per_side² sub-cells, one ray each; a sub-cell whose ray disagrees with the
  // cell's just beyond one of its edges is split 2 × 2, up to boundary_max_depth times (the
  // defaults: cells of 1/8 patch along the outline). Last, the edge is placed between each
  // disagreeing pair of neighbouring rays by boundary_edge_steps bisection rays, and each cell
  // on it counts the fraction on its ray's side (cell_coverage.hpp). A split cell's light goes
  // to its sub-cells in proportion to their own ∫ L max(0, cos θ) dω and sums to the cell's.
  // (With patch_rays_per_side > 1 every patch starts split; refinement goes on from there.)
  // Where all rays agree (open sky, an enclosed point) it costs nothing: one ray per patch.
  // Near a window the defaults cast 1.6–7.5 × as many rays (measured) and agree with portals to
  // 0.6% (tests/solver/kernels/sky_kernel_test.cpp). boundary_split_per_side = 1: no
  // refinement. Openings no patch ray passes through are missed: one holding a spherical cap of
  // radius sky_patch_ray_gap_rad (sky_patch_grid.hpp; 3.27°, 0.0102 sr at 1024 patches) never
  // is, a narrower sliver (a small window seen edge-on) may be. Portals find any opening.
  int boundary_split_per_side = 2;
  int boundary_max_depth = 2;
  int boundary_edge_steps = 4;
  // With portals: each portal piece is bisected until its form factor from the point, and the
  // form factor it would have facing the point (about its solid angle / π), are at most this
  // (1/1024 matches the default sky patches' resolution); one ray per piece, to its centroid.
  // Pieces lie wholly above or below the point's horizon (sky or ground).
  double portal_max_form_factor = 1.0 / 1024.0;
  int portal_max_depth = 18;
  double ray_epsilon_m = 1e-5;  // start offset of rays (scales with the scene)
  double ray_far_m = 1e6;       // a ray unblocked this far has left the scene
};

struct SunSampling {
  // One ray to the centre of the 0.53° solar disc, and `rim_probes` rays to points on its rim.
  // If they all agree the disc is taken as wholly visible or hidden; otherwise (a penumbra)
  // `disc_rays` rays to stratified points on the disc (a k × k concentric grid) give the
  // visible fraction. rim_probes = 0: one central ray, hard shadows.
  int rim_probes = 4;
  int disc_rays = 64;
  double ray_epsilon_m = 1e-5;
  double ray_far_m = 1e6;
};

struct SkyCounters {
  std::uint64_t sky_rays = 0;
  std::uint64_t sun_rays = 0;
  std::uint64_t portal_pieces = 0;  // pieces of portals sampled (one ray each)
  std::uint64_t sun_penumbrae = 0;  // points whose disc probes disagreed
};

// Angular radius of the sun's disc (0.53° across).
inline constexpr double kSunAngularRadiusDeg = 0.265;

// E = ∫ L(ω) V(point, ω) cos θ dω over the hemisphere of the unit `normal` (lux). With
// `portals` empty, V = 1 when a ray escapes the scene. With portals, only directions through a
// portal (from its room side) count: the integral runs over the portal polygons, each direction
// weighted by the transmittance of every portal it crosses and counted at the first portal it
// crosses, so overlapping portals do not count the sky twice.
double sky_illuminance_lux(const Vec3& point, const Vec3& normal, const SkyModel& sky,
                           const RayCaster& rays, const SkySampling& settings,
                           const std::vector<PortalOpening>& portals, SkyCounters& counters);

// The pieces of the portals through which the point would see sky or ground, those whose ray
// is blocked flagged (the portal integral of sky_illuminance_lux before the luminance:
// sky_view_illuminance_lux(out, sky) is its value).
void portal_sky_view(const Vec3& point, const Vec3& normal, const RayCaster& rays,
                     const SkySampling& settings, const std::vector<PortalOpening>& portals,
                     SkyCounters& counters, std::vector<SkyViewPiece>& out);
// Casts a kept view's rays again after a change of geometry that left the portals as they were:
// each piece's blocked flag as portal_sky_view would set it now. With `changed` (boxes holding
// every surface that came or went), only the rays that meet one of them are cast: no other
// ray can change.
void retrace_sky_view(const Vec3& point, const RayCaster& rays, const SkySampling& settings,
                      std::vector<SkyViewPiece>& view, SkyCounters& counters,
                      std::span<const Box3> changed = {});

// E = E_dn cos i × the visible fraction of the solar disc × the transmittance of every portal
// the sun's rays cross (0 without a sun, or facing away from it).
double sun_illuminance_lux(const Vec3& point, const Vec3& normal, const SkyModel& sky,
                           const RayCaster& rays, const SunSampling& settings,
                           const std::vector<PortalOpening>& portals, SkyCounters& counters);

// The same without portals.
double sun_illuminance_lux(const Vec3& point, const Vec3& normal, const SkyModel& sky,
                           const RayCaster& rays, const SunSampling& settings,
                           SkyCounters& counters);

}  // namespace imrad
