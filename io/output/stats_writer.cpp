#include "io/output/stats_writer.hpp"

#include <nlohmann/json.hpp>

#include "io/output/atomic_file.hpp"

namespace imrad {
namespace {

nlohmann::ordered_json to_object(const std::map<std::string, double>& values) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();  // {} rather than null when empty
  for (const auto& [key, value] : values) out[key] = value;
  return out;
}

}  // namespace

std::string stats_to_json(const Stats& stats) {
  const MemoryBytes& m = stats.memory_bytes;
  nlohmann::ordered_json changes = nlohmann::ordered_json::array();
  for (const ChangeStats& c : stats.changes) {
    changes.push_back({{"op", c.op},
                       {"correction_s", c.correction_s},
                       {"propagation_s", c.propagation_s},
                       {"iterations", c.iterations},
                       {"meshes_recomputed", c.meshes_recomputed},
                       {"meshes_scaled", c.meshes_scaled},
                       {"delta_shots", c.delta_shots}});
  }
  // ordered_json keeps the order of SPEC.md §4, which reads better than alphabetical.
  nlohmann::ordered_json j;
  j["method"] = stats.method;
  j["input_surfaces"] = stats.input_surfaces;
  j["convex_pieces"] = stats.convex_pieces;
  j["layers"] = stats.layers;
  j["bands_computed"] = stats.bands_computed;
  j["iterations"] = stats.iterations;
  j["convergence_ratio"] = stats.convergence_ratio;
  j["stop_reason"] = stats.stop_reason;
  j["per_layer"] = nlohmann::json::object();
  for (const auto& [layer, values] : stats.per_layer) j["per_layer"][layer] = values;
  j["wall_s"] = to_object(stats.wall_s);
  j["rays_cast"] = stats.rays_cast;
  j["patches"] = stats.patches;
  j["leaf_patches"] = stats.leaf_patches;
  j["sample_points"] = stats.sample_points;
  j["illuminance_evaluations"] = stats.illuminance_evaluations;
  j["interaction_meshes"] = stats.interaction_meshes;
  j["links"] = stats.links;
  j["memory_bytes"] = {{"patches", m.patches},
                       {"samples", m.samples},
                       {"meshes", m.meshes},
                       {"links", m.links},
                       {"acceleration_structure", m.acceleration_structure},
                       {"sky_views", m.sky_views},
                       {"total", m.total()}};
  j["peak_rss_bytes"] = stats.peak_rss_bytes;
  j["skipped"] = {{"culled_pairs", stats.skipped.culled_pairs},
                  {"unoccluded_pairs", stats.skipped.unoccluded_pairs},
                  {"receivers_facing_away", stats.skipped.receivers_facing_away},
                  {"bands_collapsed", stats.skipped.bands_collapsed},
                  {"natural_light_pairs", stats.skipped.natural_light_pairs},
                  {"sky_closed_scene", stats.skipped.sky_closed_scene}};
  j["energy_lm"] = to_object(stats.energy_lm);
  j["changes"] = changes;
  return j.dump(2) + "\n";
}

void write_stats(const Stats& stats, const std::filesystem::path& path) {
  write_text_atomically(path, stats_to_json(stats));
}

}  // namespace imrad
