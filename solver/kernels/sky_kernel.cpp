#include "solver/kernels/sky_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "solver/geometry/polygon_split.hpp"
#include "solver/kernels/polygon_form_factor.hpp"
#include "solver/kernels/sky_patch_sum.hpp"

namespace imrad {
namespace {

constexpr double kPi = std::numbers::pi;

// Shirley & Chiu's concentric map of [-1, 1]² onto the unit disc (area preserving, Cline's
// form), for stratified points on the solar disc.
Vec2 concentric_disc(double a, double b) {
  if (a == 0.0 && b == 0.0) return Vec2::Zero();
  double r = 0.0, phi = 0.0;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = 0.25 * kPi * (b / a);
  } else {
    r = b;
    phi = 0.5 * kPi - 0.25 * kPi * (a / b);
  }
  return Vec2(r * std::cos(phi), r * std::sin(phi));
}

// Tangents of a unit direction (t1 horizontal unless the direction is vertical).
void tangent_frame(const Vec3& normal, Vec3& t1, Vec3& t2) {
  const Vec3 horizontal = Vec3::UnitZ().cross(normal);
  t1 = horizontal.norm() > 1e-9 ? horizontal.normalized() : Vec3::UnitX();
  t1 = (t1 - normal * normal.dot(t1)).normalized();
  t2 = normal.cross(t1);
}

// A portal is sampled from its room side only.
bool faces_point(const PortalOpening& portal, const Vec3& point) {
  return portal.polygon.size() >= 3 && portal.transmittance > 0.0 &&
         portal.normal.dot(point - portal.polygon[0]) > 0.0;
}

struct PortalPiece {
  Vec3 direction;
  double distance_m;
  double weight_sr;  // π F, the cosine-weighted solid angle of the piece
  int portal;
  bool ground = false;  // below the point's horizon
};

void split_portal(const Vec3& point, const Vec3& normal, const Polygon& piece,
                  const Vec3& piece_normal, int portal, int depth, const SkySampling& settings,
                  std::vector<PortalPiece>& out) {
  const double form_factor = point_polygon_form_factor(point, normal, piece);
  if (form_factor <= 0.0) return;
  const Vec3 to_centroid = polygon_centroid(piece) - point;
  const double distance = to_centroid.norm();
  const bool at_point = distance <= settings.ray_epsilon_m;
  // Small in solid angle too (the form factor seen facing the piece, about Ω/π): a piece seen
  // at grazing incidence has a small form factor but may span a sky gradient.
  const bool large = form_factor > settings.portal_max_form_factor ||
                     (!at_point && point_polygon_form_factor(point, to_centroid / distance, piece) >
                                       settings.portal_max_form_factor);
  if (large && depth < settings.portal_max_depth) {
    const PolygonSplit halves = split_across_longest_edge(piece, piece_normal);
    split_portal(point, normal, halves.first, piece_normal, portal, depth + 1, settings, out);
    split_portal(point, normal, halves.second, piece_normal, portal, depth + 1, settings, out);
    return;
  }
  if (at_point) return;
  out.push_back(PortalPiece{to_centroid / distance, distance, kPi * form_factor, portal, false});
}

}  // namespace

void portal_sky_view(const Vec3& point, const Vec3& normal, const RayCaster& rays,
                     const SkySampling& settings, const std::vector<PortalOpening>& portals,
                     SkyCounters& counters, std::vector<SkyViewPiece>& out) {
  out.clear();
  std::vector<PortalPiece> pieces;
  for (std::size_t p = 0; p < portals.size(); ++p) {
    const PortalOpening& portal = portals[p];
    if (!faces_point(portal, point)) continue;
    // The part in front of the receiver's plane (the form factor clips too; this keeps every
    // piece's centroid, where its ray goes, in front).
    const Polygon visible = clip_by_plane(portal.polygon, point, normal);
    if (visible.size() < 3 || polygon_area(visible) <= 0.0) continue;
    // Sky above the point's horizon, ground below: pieces on one side each, so no piece's one
    // luminance value straddles the step between them.
    for (const Vec3& side : {Vec3(0, 0, 1), Vec3(0, 0, -1)}) {
      const Polygon part = clip_by_plane(visible, point, side);
      if (part.size() < 3 || polygon_area(part) <= 0.0) continue;
      const std::size_t first = pieces.size();
      split_portal(point, normal, part, polygon_normal(part), static_cast<int>(p), 0, settings,
                   pieces);
      for (std::size_t i = first; i < pieces.size(); ++i) pieces[i].ground = side.z() < 0.0;
    }
  }
  if (pieces.empty()) return;
  // Each piece's ray goes along its kept (quantised) direction, so that casting a kept view's
  // rays again (retrace_sky_view) gives what this does.
  std::vector<SkyViewPiece> candidates;
  std::vector<ShadowRay> batch;
  candidates.reserve(pieces.size());
  batch.reserve(pieces.size());
  for (const PortalPiece& piece : pieces) {
    candidates.push_back(make_sky_view_piece(piece.direction, piece.weight_sr, piece.ground));
    batch.push_back(ShadowRay{point, sky_view_direction(candidates.back()), settings.ray_epsilon_m,
                              settings.ray_far_m});
  }
  std::vector<std::uint8_t> blocked(batch.size());
  // One ray covers both legs: point → portal inside, portal → far away outside (portals are
  // not in the BVH, so the ray runs on through the opening and must escape).
  rays.occluded(batch, blocked);
  counters.sky_rays += batch.size();
  counters.portal_pieces += pieces.size();
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const PortalPiece& piece = pieces[i];
    const PortalCrossing crossing = cross_portals(portals, point, batch[i].direction,
                                                  settings.ray_epsilon_m, settings.ray_far_m);
    // Counted at the first portal it crosses only, when that one samples this direction
    // itself (it faces the point), so overlapping portals do not count the sky twice. That,
    // and the transmittance, are the portals' alone: kept for blocked pieces too.
    if (crossing.first >= 0 && crossing.first != piece.portal &&
        crossing.first_t < piece.distance_m - 1e-9 * (1.0 + piece.distance_m) &&
        faces_point(portals[static_cast<std::size_t>(crossing.first)], point))
      continue;
    if (crossing.transmittance <= 0.0) continue;
    SkyViewPiece kept = candidates[i];
    kept.weight_sr = static_cast<float>(piece.weight_sr * crossing.transmittance);
    set_sky_view_blocked(kept, blocked[i] != 0);
    out.push_back(kept);
  }
}

void retrace_sky_view(const Vec3& point, const RayCaster& rays, const SkySampling& settings,
                      std::vector<SkyViewPiece>& view, SkyCounters& counters,
                      std::span<const Box3> changed) {
  std::vector<ShadowRay> batch;
  std::vector<std::size_t> cast;  // indices into view of the rays in batch
  batch.reserve(view.size());
  cast.reserve(view.size());
  const BoxSet boxes({changed.begin(), changed.end()});
  constexpr double kFar = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < view.size(); ++i) {
    const Vec3 direction = sky_view_direction(view[i]);
    const bool may_change = changed.empty() || boxes.segment_meets(point, direction, 0.0, kFar);
    if (!may_change) continue;
    batch.push_back(ShadowRay{point, direction, settings.ray_epsilon_m, settings.ray_far_m});
    cast.push_back(i);
  }
  std::vector<std::uint8_t> blocked(batch.size());
  rays.occluded(batch, blocked);
  counters.sky_rays += batch.size();
  for (std::size_t k = 0; k < cast.size(); ++k)
    set_sky_view_blocked(view[cast[k]], blocked[k] != 0);
}

namespace {

// Fraction of the sun reaching the point along `direction` (0 blocked, else the portals'
// transmittance), for a batch of directions.
void sun_visibility(const Vec3& point, const std::vector<Vec3>& directions, const RayCaster& rays,
                    const SunSampling& settings, const std::vector<PortalOpening>& portals,
                    std::vector<double>& out, SkyCounters& counters) {
  std::vector<ShadowRay> batch;
  batch.reserve(directions.size());
  for (const Vec3& d : directions)
    batch.push_back(ShadowRay{point, d, settings.ray_epsilon_m, settings.ray_far_m});
  std::vector<std::uint8_t> blocked(batch.size());
  rays.occluded(batch, blocked);
  counters.sun_rays += batch.size();
  out.assign(directions.size(), 0.0);
  for (std::size_t i = 0; i < directions.size(); ++i) {
    if (blocked[i]) continue;
    out[i] = portals.empty() ? 1.0
                             : cross_portals(portals, point, directions[i], settings.ray_epsilon_m,
                                             settings.ray_far_m)
                                   .transmittance;
  }
}

}  // namespace

double sky_illuminance_lux(const Vec3& point, const Vec3& normal, const SkyModel& sky,
                           const RayCaster& rays, const SkySampling& settings,
                           const std::vector<PortalOpening>& portals, SkyCounters& counters) {
  if (portals.empty())
    return patch_sky_illuminance_lux(point, normal, sky, rays, settings, counters);
  static thread_local std::vector<SkyViewPiece> view;
  portal_sky_view(point, normal, rays, settings, portals, counters, view);
  return sky_view_illuminance_lux(view, sky);
}

double sun_illuminance_lux(const Vec3& point, const Vec3& normal, const SkyModel& sky,
                           const RayCaster& rays, const SunSampling& settings,
                           const std::vector<PortalOpening>& portals, SkyCounters& counters) {
  if (!sky.has_sun()) return 0.0;
  const Vec3& sun = sky.sun_direction();
  const double cos_incidence = normal.dot(sun);
  if (cos_incidence <= 0.0) return 0.0;
  const double direct_lux = sky.sun_direct_normal_lux() * cos_incidence;

  Vec3 t1, t2;
  tangent_frame(sun, t1, t2);
  const double tan_radius = std::tan(kSunAngularRadiusDeg * kPi / 180.0);
  const auto on_disc = [&](const Vec2& unit_disc) {
    return (sun + tan_radius * (unit_disc.x() * t1 + unit_disc.y() * t2)).normalized();
  };

  // The centre and the probes on the rim.
  std::vector<Vec3> directions{sun};
  const int probes = std::max(0, settings.rim_probes);
  for (int i = 0; i < probes; ++i) {
    const double angle = 2.0 * kPi * i / probes;
    directions.push_back(on_disc(Vec2(std::cos(angle), std::sin(angle))));
  }
  std::vector<double> seen;
  sun_visibility(point, directions, rays, settings, portals, seen, counters);
  const bool all_agree =
      std::all_of(seen.begin(), seen.end(), [&](double v) { return v == seen.front(); });
  if (all_agree || settings.disc_rays <= 1) return direct_lux * seen.front();

  // A penumbra: the visible fraction from a stratified set over the disc (equal areas).
  ++counters.sun_penumbrae;
  const int k = std::max(1, static_cast<int>(std::ceil(std::sqrt(settings.disc_rays))));
  directions.clear();
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      directions.push_back(
          on_disc(concentric_disc(2.0 * (i + 0.5) / k - 1.0, 2.0 * (j + 0.5) / k - 1.0)));
  sun_visibility(point, directions, rays, settings, portals, seen, counters);
  double sum = 0.0;
  for (double v : seen) sum += v;
  return direct_lux * sum / static_cast<double>(seen.size());
}

double sun_illuminance_lux(const Vec3& point, const Vec3& normal, const SkyModel& sky,
                           const RayCaster& rays, const SunSampling& settings,
                           SkyCounters& counters) {
  static const std::vector<PortalOpening> kNoPortals;
  return sun_illuminance_lux(point, normal, sky, rays, settings, kNoPortals, counters);
}

}  // namespace imrad
