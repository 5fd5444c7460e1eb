// The state file (io/state): a saved and loaded state equals the one saved bit for bit; a
// change applied to the loaded state gives exactly what it gives applied straight after the
// solve; a file that is not a state, of another format version, truncated, corrupt, or saved
// for a scene that has changed since is refused with one line naming the file and the reason.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "io/input_error.hpp"
#include "io/scene/change_parser.hpp"
#include "io/scene/scene_loader.hpp"
#include "io/state/state_file.hpp"
#include "solver/dynamic/change_ops.hpp"
#include "tests/io/temp_dir.hpp"

namespace imrad {
namespace {

// An open scene (rays escape: sky and sun light it) with two luminaires, a table to remove
// and an occluder, coarse enough to solve in well under a second.
const char* kScene = R"({
  "name": "state_test",
  "materials": {"grey": {"reflectance": 0.5}, "white": {"reflectance": 0.7}},
  "geometry": [
    {"polygon": [[-2,-2,0],[2,-2,0],[2,2,0],[-2,2,0]], "layer": "floor", "material": "grey"},
    {"polygon": [[-0.5,-0.5,1],[-0.5,0.5,1],[0.5,0.5,1],[0.5,-0.5,1]], "layer": "occluder",
     "material": "white"},
    {"polygon": [[1,1,0.7],[1,1.8,0.7],[1.8,1.8,0.7],[1.8,1,0.7]], "layer": "table",
     "material": "white"}
  ],
  "luminaires": [
    {"name": "bulb", "layer": "bulb", "photometry": {"type": "isotropic", "candela": 1000},
     "position": [0, 0, 2]},
    {"name": "spot", "layer": "spots", "photometry": {"type": "lambertian", "candela": 300},
     "position": [-1, 1, 1.5], "aim": [0.2, 0, -1], "lumens": 500}
  ],
  "sky": {"type": 12, "diffuse_horizontal_lux": 2000,
          "sun": {"altitude_deg": 40, "azimuth_deg": 200, "direct_normal_lux": 5000}},
  "solver": {"relative_error": 0.05, "min_sample_distance": 0.2}
})";

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_bytes(const std::filesystem::path& path) {
  return test::read_text(path);
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same_mesh(const InteractionMesh* a, const InteractionMesh* b, const std::string& what) {
  ASSERT_EQ(a == nullptr, b == nullptr) << what;
  if (a == nullptr) return;
  ASSERT_EQ(a->band_count(), b->band_count()) << what;
  EXPECT_EQ(a->root_count(), b->root_count()) << what;
  EXPECT_EQ(a->sample_points(), b->sample_points()) << what;
  EXPECT_TRUE(a->normal() == b->normal()) << what;
  ASSERT_EQ(a->nodes().size(), b->nodes().size()) << what;
  for (std::size_t i = 0; i < a->nodes().size(); ++i) {
    const auto &x = a->nodes()[i], &y = b->nodes()[i];
    EXPECT_EQ(x.first_child, y.first_child);
    EXPECT_EQ(x.vertex_offset, y.vertex_offset);
    EXPECT_EQ(x.vertex_count, y.vertex_count);
    EXPECT_EQ(x.depth, y.depth);
    EXPECT_EQ(x.root, y.root);
    EXPECT_EQ(x.samples, y.samples);
    EXPECT_EQ(std::memcmp(&x.flux_correction, &y.flux_correction, sizeof(float)), 0);
  }
  ASSERT_EQ(a->node_vertices().size(), b->node_vertices().size()) << what;
  EXPECT_TRUE(
      std::equal(a->node_vertices().begin(), a->node_vertices().end(), b->node_vertices().begin()))
      << what;
  ASSERT_EQ(a->positions().size(), b->positions().size()) << what;
  for (std::size_t i = 0; i < a->positions().size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_TRUE(same_bits(a->positions()[i][k], b->positions()[i][k])) << what;
  ASSERT_EQ(a->values().size(), b->values().size()) << what;
  // Every vertex value bit for bit (floats compared as their bytes: NaN-safe, -0 distinct).
  EXPECT_EQ(std::memcmp(a->values().data(), b->values().data(), a->values().size_bytes()), 0)
      << what;
}

// Everything the solver keeps that a change or a later solve reads.
void expect_same_state(const ImState& a, const ImState& b) {
  ASSERT_EQ(a.prepared().receivers().size(), b.prepared().receivers().size());
  ASSERT_EQ(a.layer_count(), b.layer_count());
  ASSERT_EQ(a.prepared().bands(), b.prepared().bands());
  for (std::size_t s = 0; s < a.prepared().receivers().size(); ++s) {
    const ReceiverSurface &x = a.prepared().receivers()[s], &y = b.prepared().receivers()[s];
    EXPECT_EQ(x.removed, y.removed);
    EXPECT_EQ(x.reflectance, y.reflectance);
    EXPECT_EQ(x.exitance_lm_m2, y.exitance_lm_m2);
  }
  for (std::size_t l = 0; l < a.layer_count(); ++l) {
    const LayerRecord &x = a.layer(static_cast<int>(l)), &y = b.layer(static_cast<int>(l));
    const LayerSources &xs = a.sources(static_cast<int>(l)), &ys = b.sources(static_cast<int>(l));
    EXPECT_EQ(xs.surfaces, ys.surfaces);
    EXPECT_TRUE(same_bits(xs.source_flux_lm, ys.source_flux_lm)) << l;
    EXPECT_EQ(x.sources_shot, y.sources_shot);
    EXPECT_EQ(x.shots, y.shots);
    EXPECT_TRUE(same_bits(x.last_threshold, y.last_threshold));
    EXPECT_TRUE(same_bits(x.sent_flux_lm, y.sent_flux_lm));
    EXPECT_TRUE(same_bits(x.raw_received_lm, y.raw_received_lm));
    EXPECT_TRUE(same_bits(x.received_lm, y.received_lm));
    EXPECT_TRUE(same_bits(x.abs_raw_received_lm, y.abs_raw_received_lm));
    EXPECT_EQ(xs.reflects, ys.reflects);
    EXPECT_EQ(xs.natural, ys.natural);
    ASSERT_EQ(xs.luminaires.size(), ys.luminaires.size());
    for (std::size_t k = 0; k < xs.luminaires.size(); ++k) {
      const LuminaireEmitter &p = xs.luminaires[k], &q = ys.luminaires[k];
      EXPECT_EQ(p.name, q.name);
      EXPECT_TRUE(p.luminaire.position == q.luminaire.position);
      EXPECT_TRUE(p.luminaire.frame.nadir() == q.luminaire.frame.nadir());
      EXPECT_TRUE(p.luminaire.frame.c0() == q.luminaire.frame.c0());
      EXPECT_TRUE(p.luminaire.frame.c90() == q.luminaire.frame.c90());
      EXPECT_TRUE(same_bits(p.luminaire.distribution.total_flux_lm(),
                            q.luminaire.distribution.total_flux_lm()));
      EXPECT_TRUE(same_bits(p.luminaire.distribution.max_candela(),
                            q.luminaire.distribution.max_candela()));
      EXPECT_EQ(p.luminaire.distribution.data().candela, q.luminaire.distribution.data().candela);
      EXPECT_EQ(p.luminaire.distribution.data().gamma_deg,
                q.luminaire.distribution.data().gamma_deg);
      EXPECT_EQ(p.luminaire.distribution.data().c_deg, q.luminaire.distribution.data().c_deg);
      EXPECT_TRUE(same_bits(p.luminaire.max_lit_gamma_deg, q.luminaire.max_lit_gamma_deg));
      EXPECT_EQ(p.band_factors, q.band_factors);
      EXPECT_EQ(p.lumens, q.lumens);
      EXPECT_TRUE(same_bits(p.spin_deg, q.spin_deg));
    }
  }
  ASSERT_EQ(a.prepared().sky_spec().has_value(), b.prepared().sky_spec().has_value());
  if (a.prepared().sky_spec()) {
    EXPECT_EQ(a.prepared().sky_spec()->type, b.prepared().sky_spec()->type);
    EXPECT_TRUE(same_bits(a.prepared().sky_spec()->diffuse_horizontal_lux,
                          b.prepared().sky_spec()->diffuse_horizontal_lux));
    ASSERT_EQ(a.prepared().sky_spec()->sun.has_value(), b.prepared().sky_spec()->sun.has_value());
    if (a.prepared().sky_spec()->sun) {
      EXPECT_TRUE(same_bits(a.prepared().sky_spec()->sun->altitude_deg,
                            b.prepared().sky_spec()->sun->altitude_deg));
    }
  }
  EXPECT_EQ(a.prepared().sky() == nullptr, b.prepared().sky() == nullptr);
  for (std::size_t l = 0; l < a.layer_count(); ++l)
    for (std::size_t s = 0; s < a.prepared().receivers().size(); ++s) {
      const int li = static_cast<int>(l), si = static_cast<int>(s);
      const std::string what = "layer " + std::to_string(l) + " surface " + std::to_string(s);
      EXPECT_TRUE(same_bits(a.residue(li, si), b.residue(li, si))) << what;
      expect_same_mesh(a.mesh(li, si), b.mesh(li, si), "IM " + what);
      expect_same_mesh(a.residual_mesh(li, si), b.residual_mesh(li, si), "RM " + what);
    }
  EXPECT_EQ(a.stats().iterations, b.stats().iterations);
  EXPECT_TRUE(same_bits(a.stats().convergence_ratio, b.stats().convergence_ratio));
  EXPECT_EQ(a.stats().stop_reason, b.stats().stop_reason);
  EXPECT_EQ(a.stats().rays_cast, b.stats().rays_cast);
  EXPECT_EQ(a.stats().patches, b.stats().patches);
  EXPECT_EQ(a.stats().per_layer, b.stats().per_layer);
  EXPECT_EQ(a.stats().energy_lm, b.stats().energy_lm);
  ASSERT_EQ(a.stats().changes.size(), b.stats().changes.size());
  for (std::size_t i = 0; i < a.stats().changes.size(); ++i) {
    EXPECT_EQ(a.stats().changes[i].op, b.stats().changes[i].op);
    EXPECT_EQ(a.stats().changes[i].iterations, b.stats().changes[i].iterations);
  }
}

class StateFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_path_ = dir_.path() / "scene.json";
    write_text(scene_path_, kScene);
    scene_ = load_scene(scene_path_);
    state_ = std::make_unique<ImState>(scene_, scene_.solver);
    solve(*state_, options_);
  }

  // Applies one change given as JSON, validated like a scene's change after `earlier`.
  Change apply(ImState& state, const std::string& json,
               const std::vector<std::string>& earlier = {}) {
    Change change = parse_change(json, "--op", state.prepared().scene(), earlier, dir_.path());
    apply_change(state, change, options_);
    return change;
  }

  std::string load_error(const std::filesystem::path& path) {
    try {
      load_state(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(loaded)";
  }

  test::TempDir dir_;
  std::filesystem::path scene_path_;
  Scene scene_;
  std::unique_ptr<ImState> state_;
  ShootingOptions options_;
};

TEST_F(StateFileTest, RoundTripIsExact) {
  ASSERT_GT(state_->stats().iterations, 3);  // reflections were shot: RM and residues are not empty
  bool rescaled = false;  // a layer whose meshes EnergyConservation rescaled: its scale is kept
  for (std::size_t l = 0; l < state_->layer_count(); ++l)
    rescaled = rescaled || state_->layer(static_cast<int>(l)).received_lm !=
                               state_->layer(static_cast<int>(l)).raw_received_lm;
  ASSERT_TRUE(rescaled);
  const auto file = dir_.path() / "solved.state";
  save_state(file, *state_, options_, {});
  const LoadedState loaded = load_state(file);
  EXPECT_EQ(loaded.file_bytes, std::filesystem::file_size(file));
  EXPECT_TRUE(loaded.changes.empty());
  EXPECT_EQ(loaded.options.multigrid, options_.multigrid);
  expect_same_state(*state_, *loaded.state);
  // Saving the loaded state again gives the same bytes: nothing was lost or reordered.
  const auto again = dir_.path() / "again.state";
  save_state(again, *loaded.state, loaded.options, loaded.changes);
  EXPECT_EQ(read_bytes(file), read_bytes(again));
}

TEST_F(StateFileTest, ChangesAfterLoadingEqualChangesStraightAfterTheSolve) {
  // Each op family once, in a row, saving and loading between every two: reflectance by
  // scaling, a luminaire's flux and aim (re-shot with a restored frame and distribution),
  // the sun (the sky model restored), a move and an addition (surfaces and a layer the
  // scene file does not have), a removal (the BVH rebuilt without the table).
  const std::vector<std::string> ops = {
      R"({"op": "set_reflectance", "layer": "occluder", "value": 0.3})",
      R"({"op": "lumens", "luminaire": "spot", "lumens": 800})",
      R"({"op": "aim", "luminaire": "spot", "aim": [0, 0.3, -1]})",
      R"({"op": "move", "layer": "occluder", "translate": [0.3, 0, 0.2]})",
      R"({"op": "add", "geometry": {"polygon": [[-1.5,-1.5,0.5],[-0.9,-1.5,0.5],[-0.9,-0.9,0.5],[-1.5,-0.9,0.5]],
          "layer": "shelf", "material": "grey"}})",
      R"({"op": "remove", "layer": "table"})",
      R"({"op": "set_sun", "altitude_deg": 25})",
      R"({"op": "scale_flux", "layer": "bulb", "factor": 0.5})"};
  std::unique_ptr<LoadedState> loaded;
  std::vector<std::string> history;
  const auto file = dir_.path() / "chain.state";
  save_state(file, *state_, options_, history);
  for (const std::string& op : ops) {
    loaded = std::make_unique<LoadedState>(load_state(file));
    const Change straight = apply(*state_, op, history);
    apply(*loaded->state, op, loaded->changes);
    expect_same_state(*state_, *loaded->state);
    history.push_back(straight.raw_json);
    save_state(file, *loaded->state, loaded->options, history);  // over the file just read
  }
  EXPECT_EQ(history.size(), ops.size());
  EXPECT_TRUE(state_->prepared().receivers()[2].removed);  // the table
  EXPECT_TRUE(state_->prepared().receivers()[1].removed);  // the occluder, moved
  EXPECT_EQ(loaded->state->prepared().added_surface_count(),
            2);  // the moved occluder and the shelf
  EXPECT_EQ(loaded->state->prepared().scene().layers.back().name, "shelf");
}

TEST(StateFile, SkyViewsRoundTripAndServeTheSunChange) {
  // A floor under a skylight (a portal facing down): the floor's sky views are kept, saved and
  // loaded; a sun change on the loaded state then casts no sky ray (every view is found) and
  // gives what it gives on the state that was saved.
  test::TempDir dir;
  const auto scene_path = dir.path() / "skylight.json";
  write_text(scene_path, R"({
    "materials": {"floor": {"reflectance": 0.3}, "glass": {"portal": true, "transmittance": 0.8}},
    "geometry": [
      {"polygon": [[0,0,0],[2,0,0],[2,2,0],[0,2,0]], "layer": "floor", "material": "floor"},
      {"polygon": [[0.5,0.5,3],[0.5,1.5,3],[1.5,1.5,3],[1.5,0.5,3]], "layer": "skylight", "material": "glass"}],
    "sky": {"type": 12, "diffuse_horizontal_lux": 10000,
            "sun": {"altitude_deg": 60, "azimuth_deg": 180, "direct_normal_lux": 40000}}
  })");
  const Scene scene = load_scene(scene_path);
  ImState state(scene, scene.solver);
  ShootingOptions options;
  solve(state, options);
  ASSERT_GT(state.sky_views()->view_count(), 0u);
  const auto file = dir.path() / "skylight.state";
  save_state(file, state, options, {});
  LoadedState loaded = load_state(file);
  ASSERT_NE(loaded.state->sky_views(), nullptr);
  EXPECT_EQ(loaded.state->sky_views()->view_count(), state.sky_views()->view_count());
  EXPECT_EQ(loaded.state->sky_views()->piece_count(), state.sky_views()->piece_count());
  const auto again = dir.path() / "again.state";
  save_state(again, *loaded.state, loaded.options, {});
  EXPECT_EQ(read_bytes(file), read_bytes(again));
  ShootingOptions correct_only;
  correct_only.propagate_changes = false;
  const std::string op = R"({"op": "set_sun", "altitude_deg": 40})";
  apply_change(state, parse_change(op, "--op", state.prepared().scene(), {}, dir.path()),
               correct_only);
  const std::uint64_t rays_before = loaded.state->stats().rays_cast;
  apply_change(*loaded.state,
               parse_change(op, "--op", loaded.state->prepared().scene(), {}, dir.path()),
               correct_only);
  // The same rays as the state that was never saved: its views were all restored.
  expect_same_state(state, *loaded.state);
  // A state solved without sky views saves none, loads without them, and casts the sky's rays
  // again for the same change.
  ImState bare(scene, scene.solver);
  bare.set_keep_sky_views(false);
  solve(bare, options);
  save_state(file, bare, options, {});
  LoadedState bare_loaded = load_state(file);
  const std::uint64_t bare_before = bare_loaded.state->stats().rays_cast;
  apply_change(*bare_loaded.state,
               parse_change(op, "--op", bare_loaded.state->prepared().scene(), {}, dir.path()),
               correct_only);
  EXPECT_LT(2 * (loaded.state->stats().rays_cast - rays_before),
            bare_loaded.state->stats().rays_cast - bare_before);
  EXPECT_EQ(bare_loaded.state->sky_views(), nullptr);
}

TEST_F(StateFileTest, NotAStateFile) {
  const auto file = dir_.path() / "scene_as_state.state";
  write_text(file, kScene);
  EXPECT_EQ(load_error(file),
            file.string() + ": not an imrad state file (written by imrad solve --save-state)");
  write_text(file, "");
  EXPECT_EQ(load_error(file),
            file.string() + ": not an imrad state file (written by imrad solve --save-state)");
  EXPECT_EQ(load_error(dir_.path() / "missing.state"),
            (dir_.path() / "missing.state").string() + ": cannot open the state file");
}

TEST_F(StateFileTest, OtherFormatVersionIsRefused) {
  const auto file = dir_.path() / "v.state";
  save_state(file, *state_, options_, {});
  std::string bytes = read_bytes(file);
  bytes[8] = 6;  // version, little-endian u32 at byte 8: the previous one
  write_text(file, bytes);
  EXPECT_EQ(load_error(file),
            file.string() + ": state format version 6 is not supported (this build reads version " +
                std::to_string(kStateFormatVersion) +
                "); "
                "solve the scene again with this build");
}

TEST_F(StateFileTest, TruncatedAndCorruptFilesAreRefused) {
  const auto file = dir_.path() / "t.state";
  save_state(file, *state_, options_, {});
  const std::string bytes = read_bytes(file);
  write_text(file, bytes.substr(0, bytes.size() / 2));
  EXPECT_EQ(load_error(file), file.string() +
                                  ": truncated state file: " + std::to_string(bytes.size() / 2) +
                                  " bytes, the header promises " + std::to_string(bytes.size()));
  write_text(file, bytes.substr(0, 20));
  EXPECT_EQ(load_error(file),
            file.string() + ": truncated state file: 20 bytes, the header alone has 32");
  // A flipped bit in the stored checksum, then deep in the meshes: either the checksum or a
  // consistency check (when the bit lands in an index or a count) refuses the file.
  std::string flipped = bytes;
  flipped[24] ^= 0x01;
  write_text(file, flipped);
  EXPECT_EQ(load_error(file),
            file.string() +
                ": corrupt state file: checksum mismatch (the file was altered or "
                "damaged after it was written)");
  for (const std::size_t at :
       {bytes.size() / 2, bytes.size() - bytes.size() / 3, bytes.size() - 100}) {
    flipped = bytes;
    flipped[at] ^= 0x10;
    write_text(file, flipped);
    EXPECT_EQ(load_error(file).rfind(file.string() + ": corrupt state file", 0), 0u)
        << at << ": " << load_error(file);
  }
}

TEST_F(StateFileTest, ChangedSceneIsRefusedNamingWhatChanged) {
  const auto file = dir_.path() / "s.state";
  save_state(file, *state_, options_, {});
  const std::string text = kScene;
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::string prefix =
      file.string() + ": the scene changed since the state was saved: " + scene_path_.string() +
      ": ";
  write_text(scene_path_,
             edited("\"white\": {\"reflectance\": 0.7}", "\"white\": {\"reflectance\": 0.6}"));
  EXPECT_EQ(load_error(file), prefix + "material 'white' differs; solve it again");
  write_text(scene_path_, edited("[1.8,1,0.7]", "[1.8,1,0.7],[1.4,0.9,0.7]"));
  EXPECT_EQ(load_error(file),
            prefix + "surface " + scene_path_.string() +
                ":/geometry/2 differs (geometry, layer or material); solve it again");
  write_text(scene_path_, edited("\"candela\": 1000", "\"candela\": 999"));
  EXPECT_EQ(load_error(file),
            prefix +
                "luminaire 'bulb' differs (photometry isotropic, position, aim, lumens "
                "or spectrum); solve it again");
  write_text(scene_path_, edited("\"altitude_deg\": 40", "\"altitude_deg\": 41"));
  EXPECT_EQ(load_error(file), prefix + "the sky differs; solve it again");
  // What cannot change the solution does not count: layout, the solver block, grids.
  write_text(scene_path_, edited("\"min_sample_distance\": 0.2}",
                                 "\"min_sample_distance\": 0.3},\n \"grids\": []"));
  EXPECT_EQ(load_error(file), "(loaded)");
  std::filesystem::remove(scene_path_);
  EXPECT_EQ(
      load_error(file).rfind(file.string() + ": cannot load the scene the state was solved for: " +
                                 scene_path_.string() + ": cannot open",
                             0),
      0u)
      << load_error(file);
}

}  // namespace
}  // namespace imrad
