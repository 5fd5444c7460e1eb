#pragma once
// One path of the path-traced reference (docs/maintainer/reference.md): from a probe point, cosine-
// weighted bounces off the Lambertian receivers of a ImState, with next-event estimation
// at every vertex towards the luminaires, the luminous surfaces, the sun and (through portals)
// the sky. Light is credited to the layer it arrives from at the probe: the luminaire, sky or
// sun for direct light, else the layer of the first surface the path hits. With portals and a
// sun, every vertex also samples the sunlit patches the beam makes in the room (next events to
// them, balanced against the bounces that reach the same patches: SunPatchSampler).
#include <memory>
#include <span>
#include <vector>

#include "solver/prepared/prepared_scene.hpp"
#include "solver/reference/path_rng.hpp"
#include "solver/reference/portal_sampler.hpp"
#include "solver/reference/sun_patch_sampler.hpp"

namespace imrad {

struct PathSettings {
  int russian_roulette_depth = 3;  // vertices before Russian roulette starts
  int max_depth = 100000;          // a guard only: with ρ < 1 paths end long before
  // Next events towards the sun's patches (a one-bounce estimate through the portals, with
  // MIS against the bounces). Off: the plain estimator, for comparison; same expectation.
  bool sun_patches = true;
  // Next events to the sky (through portals) and to the sun's patches taken at the probe point,
  // where direct daylight and the nearest patches are; one per vertex further on. Balanced as
  // n_i p_i (Veach 1997): several light samples cost less than as many more paths.
  int probe_sky_samples = 4;
  int probe_patch_samples = 4;
};

// Per-thread working storage of the estimator.
struct PathScratch {
  std::vector<double> beta;  // path throughput per band
  PortalSampler portals;
  std::vector<double> portal_hits;
};

class PathEstimator {
 public:
  // `column_layers`: the layers results are split into, in column order (others get nothing;
  // a path whose first surface is in none of them is dropped).
  PathEstimator(const PreparedScene& prepared, const std::vector<int>& column_layers,
                const PathSettings& settings);
  ~PathEstimator();
  PathEstimator(const PathEstimator&) = delete;
  PathEstimator& operator=(const PathEstimator&) = delete;

  std::size_t columns() const { return column_count_; }
  // Adds one path's estimate of the illuminance (lux, photometric) on the side `normal` (unit)
  // faces at `position` into out[column].
  void trace(const Vec3& position, const Vec3& normal, PathRng& rng, PathScratch& scratch,
             std::span<double> out) const;
  std::uint64_t rays_cast() const { return rays_->rays_cast(); }

 private:
  struct LuminousPiece {
    SampledPolygon shape;
    std::vector<double> exitance_lm_m2;  // per band
    double photometric_exitance_lm_m2 = 0.0;
    double probability = 0.0;  // of being chosen for next-event estimation (∝ flux)
    int column = -1;
  };
  struct LuminaireRef {
    const LuminaireEmitter* emitter;
    int column;
  };
  struct Blocker {
    int surface;            // receiver index
    int luminous;           // index into luminous_, or -1
    double plane_offset_m;  // n · p on the polygon's plane
  };

  double weighted(const std::vector<double>& beta, const std::vector<double>& spectrum) const;
  double weighted(const std::vector<double>& beta) const;
  double transmittance(const Vec3& x, const Vec3& direction, double t_far) const;
  // `bsdf_density`: area density (1/m²) with which the bounce from the previous vertex reached
  // x, for the sun's MIS weight; 0 at the probe point (its direct sun is not balanced).
  void next_events(const Vec3& x, const Vec3& n, int depth, int path_column, double bsdf_density,
                   PathRng& rng, PathScratch& scratch, std::span<double> out) const;
  // One of `samples` patch events at x (their estimates add up).
  void sun_patch_event(const Vec3& x, const Vec3& n, int depth, int path_column, int samples,
                       PathRng& rng, PathScratch& scratch, std::span<double> out) const;
  int sky_samples(int depth) const { return depth == 0 ? settings_.probe_sky_samples : 1; }
  int patch_samples(int depth) const { return depth == 0 ? settings_.probe_patch_samples : 1; }

  const PreparedScene& prepared_;
  PathSettings settings_;
  std::size_t column_count_ = 0;
  std::vector<double> weights_;
  std::unique_ptr<RayCaster> rays_;
  std::vector<Blocker> blockers_;
  std::vector<int> surface_column_;  // receiver index → column
  std::vector<LuminousPiece> luminous_;
  std::vector<double> luminous_cdf_;
  std::vector<LuminaireRef> luminaires_;
  const SkyModel* sky_ = nullptr;
  int sky_column_ = -1, sun_column_ = -1;
  double sun_cos_max_ = 1.0;
  SunPatchSampler sun_patches_;  // empty unless settings_.sun_patches, a sun and portals
  double epsilon_m_ = 1e-5, far_m_ = 1e6;
};

}  // namespace imrad
