#pragma once
// One path of the path-traced reference (docs/reference.md): from a probe point, cosine-
// weighted bounces off the Lambertian receivers of a SolverState, with next-event estimation
// at every vertex towards the luminaires, the luminous surfaces, the sun and (through portals)
// the sky. Light is credited to the layer it arrives from at the probe: the luminaire, sky or
// sun for direct light, else the layer of the first surface the path hits.
#include <memory>
#include <span>
#include <vector>

#include "solver/reference/path_rng.hpp"
#include "solver/reference/portal_sampler.hpp"
#include "solver/shooting/solver_state.hpp"

namespace imrad {

struct PathSettings {
  int russian_roulette_depth = 3;  // vertices before Russian roulette starts
  int max_depth = 100000;          // a guard only: with ρ < 1 paths end long before
};

// Per-thread working storage of the estimator.
struct PathScratch {
  std::vector<double> beta;  // path throughput per band
  PortalSampler portals;
};

class PathEstimator {
 public:
  // `column_layers`: the layers results are split into, in column order (others get nothing;
  // a path whose first surface is in none of them is dropped).
  PathEstimator(const SolverState& state, const std::vector<int>& column_layers,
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
    int surface;   // receiver index
    int luminous;  // index into luminous_, or -1
    double plane_offset_m;  // n · p on the polygon's plane
  };

  double weighted(const std::vector<double>& beta, const std::vector<double>& spectrum) const;
  double weighted(const std::vector<double>& beta) const;
  double transmittance(const Vec3& x, const Vec3& direction, double t_far) const;
  void next_events(const Vec3& x, const Vec3& n, int depth, int path_column, PathRng& rng,
                   PathScratch& scratch, std::span<double> out) const;

  const SolverState& state_;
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
  double epsilon_m_ = 1e-5, far_m_ = 1e6;
};

}  // namespace imrad
