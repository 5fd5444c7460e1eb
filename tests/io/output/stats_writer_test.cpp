#include "io/output/stats_writer.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "io/output/process_memory.hpp"
#include "tests/io/temp_dir.hpp"

namespace imrad {
namespace {

// Every field distinct, so a swapped key cannot pass.
Stats sample_stats() {
  Stats s;
  s.method = "hr";
  s.input_surfaces = 11;
  s.convex_pieces = 12;
  s.layers = 3;
  s.bands_computed = 2;
  s.iterations = 14;
  s.convergence_ratio = 0.0087;
  s.wall_s = {{"total", 2.5}, {"shoot", 1.75}, {"setup", 0.125}};
  s.rays_cast = 123456789012ull;
  s.patches = 15;
  s.leaf_patches = 16;
  s.sample_points = 17;
  s.illuminance_evaluations = 18;
  s.interaction_meshes = 19;
  s.links = 20;
  s.memory_bytes = {21, 22, 23, 24, 25, 31};
  s.peak_rss_bytes = 26;
  s.skipped = {27, 28, 29, 30};
  s.energy_lm = {{"emitted", 3000.0}, {"absorbed", 2900.5}};
  s.changes = {{"set_reflectance", 0.01, 0.5, 3, 4, 5}, {"remove", 0.02, 0.75, 6, 7, 8, 5}};
  return s;
}

TEST(StatsWriter, JsonHoldsEveryKeyWithItsValue) {
  const Stats s = sample_stats();
  const nlohmann::json j = nlohmann::json::parse(stats_to_json(s));
  const std::set<std::string> keys = {"method",
                                      "input_surfaces",
                                      "convex_pieces",
                                      "layers",
                                      "bands_computed",
                                      "iterations",
                                      "convergence_ratio",
                                      "stop_reason",
                                      "per_layer",
                                      "wall_s",
                                      "rays_cast",
                                      "patches",
                                      "leaf_patches",
                                      "sample_points",
                                      "illuminance_evaluations",
                                      "interaction_meshes",
                                      "links",
                                      "memory_bytes",
                                      "peak_rss_bytes",
                                      "skipped",
                                      "energy_lm",
                                      "changes"};
  std::set<std::string> got;
  for (const auto& [key, value] : j.items()) got.insert(key);
  EXPECT_EQ(got, keys);

  EXPECT_EQ(j["method"], "hr");
  EXPECT_EQ(j["input_surfaces"], 11);
  EXPECT_EQ(j["convex_pieces"], 12);
  EXPECT_EQ(j["layers"], 3);
  EXPECT_EQ(j["bands_computed"], 2);
  EXPECT_EQ(j["iterations"], 14);
  EXPECT_EQ(j["convergence_ratio"].get<double>(), 0.0087);  // nlohmann prints round-trip digits
  EXPECT_EQ(j["wall_s"], (nlohmann::json{{"total", 2.5}, {"shoot", 1.75}, {"setup", 0.125}}));
  EXPECT_EQ(j["rays_cast"].get<std::uint64_t>(), 123456789012ull);
  EXPECT_EQ(j["patches"], 15);
  EXPECT_EQ(j["leaf_patches"], 16);
  EXPECT_EQ(j["sample_points"], 17);
  EXPECT_EQ(j["illuminance_evaluations"], 18);
  EXPECT_EQ(j["interaction_meshes"], 19);
  EXPECT_EQ(j["links"], 20);
  EXPECT_EQ(j["memory_bytes"], (nlohmann::json{{"patches", 21},
                                               {"samples", 22},
                                               {"meshes", 23},
                                               {"links", 24},
                                               {"acceleration_structure", 25},
                                               {"sky_views", 31},
                                               {"total", 21 + 22 + 23 + 24 + 25 + 31}}));
  EXPECT_EQ(j["peak_rss_bytes"], 26);
  EXPECT_EQ(j["skipped"], (nlohmann::json{{"culled_pairs", 27},
                                          {"unoccluded_pairs", 28},
                                          {"receivers_facing_away", 29},
                                          {"bands_collapsed", 30},
                                          {"natural_light_pairs", 0},
                                          {"sky_closed_scene", 0}}));
  EXPECT_EQ(j["energy_lm"], (nlohmann::json{{"emitted", 3000.0}, {"absorbed", 2900.5}}));
  ASSERT_EQ(j["changes"].size(), 2u);
  EXPECT_EQ(j["changes"][1], (nlohmann::json{{"op", "remove"},
                                             {"correction_s", 0.02},
                                             {"propagation_s", 0.75},
                                             {"iterations", 6},
                                             {"meshes_recomputed", 7},
                                             {"meshes_scaled", 8},
                                             {"delta_shots", 5}}));
  EXPECT_EQ(j["changes"][0]["op"], "set_reflectance");
}

TEST(StatsWriter, EmptyMapsAndListsAreObjectsAndArrays) {
  const nlohmann::json j = nlohmann::json::parse(stats_to_json(Stats{}));
  EXPECT_TRUE(j["wall_s"].is_object());
  EXPECT_TRUE(j["energy_lm"].is_object());
  EXPECT_TRUE(j["changes"].is_array());
  EXPECT_TRUE(j["changes"].empty());
}

TEST(StatsWriter, FileIsPrettyPrintedWithTwoSpaces) {
  test::TempDir dir;
  write_stats(sample_stats(), dir.path() / "stats.json");
  const std::string text = test::read_text(dir.path() / "stats.json");
  EXPECT_EQ(text.rfind("{\n  \"method\": \"hr\",\n  \"input_surfaces\": 11,", 0), 0u) << text;
  EXPECT_NE(text.find("\n    \"culled_pairs\": 27"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(text), nlohmann::json::parse(stats_to_json(sample_stats())));
  EXPECT_EQ(test::list_dir(dir.path()), std::vector<std::string>{"stats.json"});
}

TEST(ProcessMemory, PeakRssCoversMemoryTouchedByThisProcess) {
  constexpr std::size_t kBytes = 64u << 20;
  std::vector<unsigned char> block(kBytes, 1);  // value-initialised: every page is touched
  unsigned sum = 0;
  for (std::size_t i = 0; i < kBytes; i += 4096) sum += block[i];
  ASSERT_EQ(sum, kBytes / 4096);
  // The high-water mark includes these resident 64 MiB (plus the program itself).
  EXPECT_GE(peak_rss_bytes(), kBytes);
  EXPECT_LT(peak_rss_bytes(), std::uint64_t{64} << 30);  // and is in bytes, not a wild value
}

}  // namespace
}  // namespace imrad
