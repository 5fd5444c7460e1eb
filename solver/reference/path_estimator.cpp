#include "solver/reference/path_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace imrad {
namespace {

constexpr double kPi = std::numbers::pi;

int column_of(const std::vector<int>& column_of_layer, int layer) {
  return layer >= 0 && static_cast<std::size_t>(layer) < column_of_layer.size()
             ? column_of_layer[static_cast<std::size_t>(layer)]
             : -1;
}

std::size_t pick(const std::vector<double>& cdf, double u) {
  const auto it = std::upper_bound(cdf.begin(), cdf.end(), u * cdf.back());
  return std::min(static_cast<std::size_t>(it - cdf.begin()), cdf.size() - 1);
}

}  // namespace

PathEstimator::PathEstimator(const PreparedScene& prepared, const std::vector<int>& column_layers,
                             const PathSettings& settings)
    : prepared_(prepared),
      settings_(settings),
      column_count_(column_layers.size()),
      weights_(prepared.photopic_weights()) {
  std::vector<int> column_of_layer(prepared.layer_count(), -1);
  for (std::size_t c = 0; c < column_layers.size(); ++c)
    column_of_layer[static_cast<std::size_t>(column_layers[c])] = static_cast<int>(c);

  // Our own BVH over the active receivers, remembering each polygon's surface.
  const std::vector<ReceiverSurface>& receivers = prepared.receivers();
  std::vector<Polygon> polygons;
  surface_column_.assign(receivers.size(), -1);
  for (std::size_t i = 0; i < receivers.size(); ++i) {
    const ReceiverSurface& r = receivers[i];
    surface_column_[i] = column_of(column_of_layer, r.layer);
    if (!r.active()) continue;
    for (const Polygon& piece : r.pieces) {
      int luminous = -1;
      if (r.emits()) {
        LuminousPiece l;
        l.shape = prepare_polygon(piece);
        l.exitance_lm_m2 = r.exitance_lm_m2;
        l.photometric_exitance_lm_m2 = photometric_value(r.exitance_lm_m2, weights_);
        l.column = surface_column_[i];
        if (l.shape.area_m2 > 0.0 && l.photometric_exitance_lm_m2 > 0.0) {
          luminous = static_cast<int>(luminous_.size());
          luminous_.push_back(std::move(l));
        }
      }
      blockers_.push_back(Blocker{static_cast<int>(i), luminous, r.normal.dot(piece.front())});
      polygons.push_back(piece);
    }
  }
  rays_ = make_embree_ray_caster(polygons);

  // Luminous pieces are chosen in proportion to their flux.
  double flux = 0.0;
  for (const LuminousPiece& l : luminous_) {
    flux += l.photometric_exitance_lm_m2 * l.shape.area_m2;
    luminous_cdf_.push_back(flux);
  }
  for (LuminousPiece& l : luminous_)
    l.probability = l.photometric_exitance_lm_m2 * l.shape.area_m2 / flux;

  for (std::size_t l = 0; l < prepared.layer_count(); ++l) {
    const int column = column_of(column_of_layer, static_cast<int>(l));
    if (column < 0) continue;
    for (const LuminaireEmitter& e : prepared.layer(static_cast<int>(l)).luminaires)
      if (e.luminaire.distribution.total_flux_lm() > 0.0) luminaires_.push_back({&e, column});
  }

  sky_ = prepared.sky();
  const Scene& scene = prepared.scene();
  if (sky_ != nullptr && scene.sky) {
    // The ground counts as the sky's even when the sky itself is dark (sun only).
    if (sky_->diffuse_horizontal_lux() > 0.0 || sky_->ground_luminance_cd_m2() > 0.0)
      sky_column_ = column_of(column_of_layer, scene.find_layer(scene.sky->sky_layer));
    if (sky_->has_sun())
      sun_column_ = column_of(column_of_layer, scene.find_layer(scene.sky->sun_layer));
  }
  sun_cos_max_ = std::cos(kSunAngularRadiusDeg * kPi / 180.0);
  if (settings_.sun_patches && sun_column_ >= 0) sun_patches_ = SunPatchSampler(prepared.portals());
  epsilon_m_ = prepared.visibility().ray_epsilon_m;
  far_m_ = 100.0 * prepared.scene_diameter_m();
}

PathEstimator::~PathEstimator() = default;

double PathEstimator::weighted(const std::vector<double>& beta,
                               const std::vector<double>& spectrum) const {
  double v = 0.0;
  for (std::size_t b = 0; b < beta.size(); ++b) v += weights_[b] * beta[b] * spectrum[b];
  return v;
}

double PathEstimator::weighted(const std::vector<double>& beta) const {
  double v = 0.0;
  for (std::size_t b = 0; b < beta.size(); ++b) v += weights_[b] * beta[b];
  return v;
}

double PathEstimator::transmittance(const Vec3& x, const Vec3& direction, double t_far) const {
  const std::vector<PortalOpening>& portals = prepared_.portals();
  if (portals.empty()) return 1.0;
  // Portals are not in the BVH: light crossing one is attenuated by its transmittance.
  return cross_portals(portals, x, direction, epsilon_m_, t_far).transmittance;
}

void PathEstimator::next_events(const Vec3& x, const Vec3& n, int depth, int path_column,
                                double bsdf_density, PathRng& rng, PathScratch& scratch,
                                std::span<double> out) const {
  const auto column = [&](int light_column) { return depth == 0 ? light_column : path_column; };
  const std::vector<double>& beta = scratch.beta;

  // Point luminaires: E = I(C, γ) cos θ / d², the inverse-square law (luminaire_kernel.hpp).
  for (const LuminaireRef& ref : luminaires_) {
    const PointLuminaire& lum = ref.emitter->luminaire;
    const Vec3 to_luminaire = lum.position - x;
    const double d2 = to_luminaire.squaredNorm();
    if (d2 <= 0.0) continue;
    const double d = std::sqrt(d2);
    const Vec3 dir = to_luminaire / d;
    const double cos_x = n.dot(dir);
    if (cos_x <= 0.0) continue;
    const PhotometricAngles angles = lum.frame.angles_of(-to_luminaire);
    if (angles.gamma_deg > lum.max_lit_gamma_deg) continue;
    const double candela = lum.distribution.candela(angles.c_deg, angles.gamma_deg);
    if (candela <= 0.0) continue;
    if (rays_->occluded(ShadowRay{x, dir, epsilon_m_, d - epsilon_m_})) continue;
    const double lux = candela * cos_x / d2 * transmittance(x, dir, d - epsilon_m_);
    out[static_cast<std::size_t>(column(ref.column))] +=
        lux * weighted(beta, ref.emitter->band_factors);
  }

  // The sun: one uniform direction in its 0.53° disc; E = E_dn cos i × visibility × τ. Past
  // the probe point, the previous vertex's sun-patch events also reached this light: the balance
  // heuristic in area measure at x, p_bsdf / (p_bsdf + m p_patch) for m patch samples there
  // (Veach 1997).
  if (sun_column_ >= 0) {
    const Vec3& sun = sky_->sun_direction();
    const double cos_i = n.dot(sun);
    if (cos_i > 0.0) {
      const Vec3 dir =
          sample_uniform_cone(DirectionFrame(sun), sun_cos_max_, rng.uniform(), rng.uniform());
      if (n.dot(dir) > 0.0 && !rays_->occluded(ShadowRay{x, dir, epsilon_m_, far_m_})) {
        double mis = 1.0;
        if (bsdf_density > 0.0 && !sun_patches_.empty()) {
          const double p_patch =
              static_cast<double>(patch_samples(depth - 1)) *
              sun_patches_.area_density(x, n, dir, epsilon_m_, scratch.portal_hits);
          mis = bsdf_density / (bsdf_density + p_patch);
        }
        out[static_cast<std::size_t>(column(sun_column_))] +=
            sky_->sun_direct_normal_lux() * cos_i * transmittance(x, dir, far_m_) * weighted(beta) *
            mis;
      }
    }
  }

  // Luminous surfaces: a point by area on a piece chosen by flux, weighted against the
  // cosine-weighted directions by the balance heuristic (Veach 1997): f / (p_light + p_bsdf).
  if (!luminous_.empty()) {
    const LuminousPiece& piece = luminous_[pick(luminous_cdf_, rng.uniform())];
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const Vec3 to_point = sample_polygon_point(piece.shape, u1, u2) - x;
    const double d = to_point.norm();
    if (d > epsilon_m_) {
      const Vec3 dir = to_point / d;
      const double cos_x = n.dot(dir), cos_y = -piece.shape.normal.dot(dir);
      if (cos_x > 0.0 && cos_y > 0.0 &&
          !rays_->occluded(ShadowRay{x, dir, epsilon_m_, d - epsilon_m_})) {
        const double p_light = piece.probability * d * d / (piece.shape.area_m2 * cos_y);
        // L = M / π (Lambertian emitter).
        const double value =
            cos_x / (kPi * (p_light + cos_x / kPi)) * transmittance(x, dir, d - epsilon_m_);
        out[static_cast<std::size_t>(column(piece.column))] +=
            value * weighted(beta, piece.exitance_lm_m2);
      }
    }
  }

  // Sky through portals: a point on a portal piece, balance heuristic against the cosine
  // directions (whose escapes use scratch.portals.pdf for their weight).
  const int sky_count = sky_samples(depth);
  for (int s = 0; sky_column_ >= 0 && !scratch.portals.empty() && s < sky_count; ++s) {
    const double u0 = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
    const Vec3 dir = scratch.portals.sample(u0, u1, u2);
    const double cos_x = n.dot(dir);
    if (cos_x > 0.0 && !rays_->occluded(ShadowRay{x, dir, epsilon_m_, far_m_})) {
      const double p_light = scratch.portals.pdf(dir);
      if (p_light > 0.0) {
        const double value = sky_->luminance_cd_m2(dir) * transmittance(x, dir, far_m_) * cos_x /
                             (static_cast<double>(sky_count) * p_light + cos_x / kPi);
        out[static_cast<std::size_t>(column(sky_column_))] += value * weighted(beta);
      }
    }
  }

  // (Not at the last vertex the guard allows: no bounce would carry its complement.)
  const int patch_count = patch_samples(depth);
  for (int s = 0; !sun_patches_.empty() && depth + 1 < settings_.max_depth && s < patch_count; ++s)
    sun_patch_event(x, n, depth, path_column, patch_count, rng, scratch, out);
}

// The sun's patches, one bounce ahead: y is a beam sample's first hit in the room, lit with
// E = E_dn (n_y·s) τ, a Lambertian reflector of radiance ρ E / π seen from x; the estimate
// f / (p_patch + p_bsdf) in area measure at y is the balance heuristic (Veach 1997) against the
// bounce x → y followed by the sun's next event at y (which takes the complementary weight).
void PathEstimator::sun_patch_event(const Vec3& x, const Vec3& n, int depth, int path_column,
                                    int samples, PathRng& rng, PathScratch& scratch,
                                    std::span<double> out) const {
  const Vec3& sun = sky_->sun_direction();
  const double v1 = rng.uniform(), v2 = rng.uniform();
  const double u0 = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
  const Vec3 d = sample_uniform_cone(DirectionFrame(sun), sun_cos_max_, v1, v2);
  const double beam_m2 = sun_patches_.beam_area_m2(d);
  if (!(beam_m2 > 0.0)) return;
  const Vec3 w = sun_patches_.sample(d, u0, u1, u2);
  const RayHit hit = rays_->intersect(ShadowRay{w, -d, epsilon_m_, far_m_});
  if (!hit.hit()) return;
  const Blocker& blocker = blockers_[static_cast<std::size_t>(hit.polygon)];
  const ReceiverSurface& surface = prepared_.receivers()[static_cast<std::size_t>(blocker.surface)];
  const Vec3& n_y = surface.normal;
  const double cos_i = n_y.dot(sun);  // as the sun's next event at y weighs it
  if (!(n_y.dot(d) > 0.0) || !(cos_i > 0.0)) return;
  const int column =
      depth == 0 ? surface_column_[static_cast<std::size_t>(blocker.surface)] : path_column;
  if (column < 0) return;
  const double reflected = weighted(scratch.beta, surface.reflectance);
  if (!(reflected > 0.0)) return;

  // On the polygon's plane (as the bounces put their hits), then off it for the sun's ray.
  Vec3 y = w - hit.t * d;
  y -= n_y * (n_y.dot(y) - blocker.plane_offset_m);
  const Vec3 y_off = y + epsilon_m_ * n_y;
  const Vec3 to_y = y - x;
  const double r2 = to_y.squaredNorm();
  const double r = std::sqrt(r2);
  if (!(r > 2.0 * epsilon_m_)) return;
  const Vec3 omega = to_y / r;
  const double cos_x = n.dot(omega), cos_y = -n_y.dot(omega);
  if (!(cos_x > 0.0) || !(cos_y > 0.0)) return;
  if (rays_->occluded(ShadowRay{x, omega, epsilon_m_, r - epsilon_m_})) return;
  if (rays_->occluded(ShadowRay{y_off, d, epsilon_m_, far_m_})) return;  // shaded outside

  // Beam samples through every entry piece on y's line reach y; at least this one did.
  const int entries = std::max(1, sun_patches_.entries(y_off, d, epsilon_m_, scratch.portal_hits));
  const double p_patch = static_cast<double>(samples * entries) * n_y.dot(d) / beam_m2;
  const double p_bsdf = cos_x * cos_y / (kPi * r2);  // cos_x / π per sr, times dω/dA_y
  const double tau = transmittance(y_off, d, far_m_) * transmittance(x, omega, r - epsilon_m_);
  const double f = sky_->sun_direct_normal_lux() * cos_i * tau / kPi * cos_x * cos_y / r2;
  out[static_cast<std::size_t>(column)] += f / (p_patch + p_bsdf) * reflected;
}

void PathEstimator::trace(const Vec3& position, const Vec3& normal, PathRng& rng,
                          PathScratch& scratch, std::span<double> out) const {
  const std::vector<ReceiverSurface>& receivers = prepared_.receivers();
  const std::vector<PortalOpening>& portals = prepared_.portals();
  const bool portal_sky = sky_column_ >= 0 && !portals.empty();
  std::vector<double>& beta = scratch.beta;
  beta.assign(weights_.size(), 1.0);
  Vec3 x = position, n = normal;
  int path_column = -1;       // the layer of the first surface hit, once there is one
  double bsdf_density = 0.0;  // area density of the bounce that reached x (0: the probe)

  for (int depth = 0; depth < settings_.max_depth; ++depth) {
    if (portal_sky)
      scratch.portals.prepare(portals, x, n);
    else
      scratch.portals.clear();
    next_events(x, n, depth, path_column, bsdf_density, rng, scratch, out);

    // Continue along a cosine-weighted direction (density cos θ / π).
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const Vec3 dir = sample_cosine_hemisphere(DirectionFrame(n), u1, u2);
    const double cos_x = n.dot(dir);
    if (!(cos_x > 0.0)) break;
    const double p_bsdf = cos_x / kPi;
    const RayHit hit = rays_->intersect(ShadowRay{x, dir, epsilon_m_, far_m_});
    const double tau = transmittance(x, dir, hit.hit() ? hit.t : far_m_);

    if (!hit.hit()) {
      // Left the scene: the sky above the horizon, the ground below it.
      const int column = depth == 0 ? sky_column_ : path_column;
      if (sky_column_ >= 0 && column >= 0) {
        const double p_light =
            portal_sky ? static_cast<double>(sky_samples(depth)) * scratch.portals.pdf(dir) : 0.0;
        out[static_cast<std::size_t>(column)] +=
            sky_->luminance_cd_m2(dir) * tau * cos_x / (p_bsdf + p_light) * weighted(beta);
      }
      break;
    }
    const Blocker& blocker = blockers_[static_cast<std::size_t>(hit.polygon)];
    const ReceiverSurface& surface = receivers[static_cast<std::size_t>(blocker.surface)];
    const double cos_y = -surface.normal.dot(dir);
    if (!(cos_y > 0.0)) break;  // the back of a one-sided surface: black
    if (depth == 0) path_column = surface_column_[static_cast<std::size_t>(blocker.surface)];
    if (path_column < 0) break;
    for (double& b : beta) b *= tau;

    if (blocker.luminous >= 0) {
      // Emission seen by the cosine direction, the other half of the balance heuristic.
      const LuminousPiece& piece = luminous_[static_cast<std::size_t>(blocker.luminous)];
      const double p_light = piece.probability * hit.t * hit.t / (piece.shape.area_m2 * cos_y);
      out[static_cast<std::size_t>(path_column)] +=
          cos_x / (kPi * (p_bsdf + p_light)) * weighted(beta, piece.exitance_lm_m2);
    }

    // Lambertian reflection: f cos θ / p = ρ for a cosine-weighted direction.
    double max_reflectance = 0.0;
    for (std::size_t b = 0; b < beta.size(); ++b) {
      beta[b] *= surface.reflectance[b];
      max_reflectance = std::max(max_reflectance, surface.reflectance[b]);
    }
    if (!(max_reflectance > 0.0)) break;
    if (depth + 1 >= settings_.russian_roulette_depth) {
      // Russian roulette, survival ∝ albedo; the survivors' weight is divided by it (unbiased).
      const double survive = std::min(1.0, max_reflectance);
      if (rng.uniform() >= survive) break;
      for (double& b : beta) b /= survive;
    }
    // The hit moved onto the polygon's plane (Embree's t is single precision), then off it.
    Vec3 y = x + hit.t * dir;
    y -= surface.normal * (surface.normal.dot(y) - blocker.plane_offset_m);
    x = y + epsilon_m_ * surface.normal;
    n = surface.normal;
    bsdf_density = p_bsdf * cos_y / (hit.t * hit.t);
  }
}

}  // namespace imrad
