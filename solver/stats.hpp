#pragma once
// Every counter a user may ask about lives here: filled by the solver, written by io (stats.json).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace imrad {

struct SkippedWork {
  std::uint64_t culled_pairs = 0;      // emitter/receiver pairs that cannot exchange light
  std::uint64_t unoccluded_pairs = 0;  // pairs proven unoccluded: no shadow rays cast
  std::uint64_t receivers_facing_away = 0;
  std::uint64_t bands_collapsed = 0;      // declared bands not computed (grey scene)
  std::uint64_t natural_light_pairs = 0;  // receivers that see no portal, or face from the sun
  std::uint64_t sky_closed_scene = 0;     // 1: no ray leaves the scene, sky and sun skipped
};

struct MemoryBytes {
  std::uint64_t patches = 0;
  std::uint64_t samples = 0;
  std::uint64_t meshes = 0;
  std::uint64_t links = 0;
  std::uint64_t acceleration_structure = 0;
  std::uint64_t sky_views = 0;  // kept for changes of sky and sun (sky_view_cache.hpp)
  std::uint64_t total() const {
    return patches + samples + meshes + links + acceleration_structure + sky_views;
  }
};

struct ChangeStats {
  std::string op;
  double correction_s = 0.0;
  double propagation_s = 0.0;
  int iterations = 0;
  int meshes_recomputed = 0;
  int meshes_scaled = 0;
  int delta_shots = 0;  // propagation shots of what a layer sends more or less (shoot_layer_delta)
};

struct Stats {
  std::string method = "im";
  int input_surfaces = 0;
  int convex_pieces = 0;
  int layers = 0;
  int bands_computed = 1;
  int iterations = 0;
  int delta_shots = 0;  // of the iterations, shots of a change (not kept in state files)
  double convergence_ratio = 0.0;
  // "converged", "max_iterations", "stalled" (the residue stopped falling: it has reached
  // the noise of re-meshing at the final threshold), "no_sources".
  std::string stop_reason = "converged";
  std::map<std::string, double> wall_s;  // "total" and one entry per phase
  std::uint64_t rays_cast = 0;
  std::uint64_t patches = 0;  // nodes of all interaction meshes
  std::uint64_t leaf_patches = 0;
  std::uint64_t sample_points = 0;            // extra sample points (not patch vertices)
  std::uint64_t illuminance_evaluations = 0;  // vertices + samples computed
  std::uint64_t interaction_meshes = 0;
  std::uint64_t links = 0;  // HR only
  MemoryBytes memory_bytes;
  std::uint64_t peak_rss_bytes = 0;
  SkippedWork skipped;
  std::map<std::string, double> energy_lm;  // emitted, absorbed, escaped, unshot ...
  // Per emitting layer: shots, patches, leaf_patches, sample_points of its IM(E,·).
  std::map<std::string, std::map<std::string, double>> per_layer;
  std::vector<ChangeStats> changes;
};

}  // namespace imrad
