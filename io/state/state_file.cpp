#include "io/state/state_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "io/input_error.hpp"
#include "io/output/atomic_file.hpp"
#include "io/output/write_failure.hpp"
#include "io/scene/scene_loader.hpp"
#include "io/state/scene_fingerprint.hpp"
#include "io/state/state_parts.hpp"

namespace imrad {
namespace {

using state_io::StateReader;
using state_io::StateWriter;
using state_io::tag;

// Header: magic, u32 version, u32 reserved, u64 payload bytes, u64 payload checksum.
constexpr std::array<char, 8> kMagic = {'I', 'M', 'R', 'A', 'D', '-', 'S', 'T'};
constexpr std::size_t kHeaderBytes = 32;

// Mesh presence per (layer, surface): IM(E,R), RM(E,R), and RM a bit-exact copy of IM (the
// usual case for layers that have not shot since R's layer did; stored once).
constexpr std::uint8_t kHasMesh = 1, kHasResidual = 2, kResidualIsMesh = 4;

bool same_mesh(const InteractionMesh& a, const InteractionMesh& b) {
  if (a.band_count() != b.band_count() || a.normal() != b.normal() ||
      a.root_count() != b.root_count() || a.sample_points() != b.sample_points() ||
      a.nodes().size() != b.nodes().size() ||
      a.node_vertices().size() != b.node_vertices().size() ||
      a.positions().size() != b.positions().size() || a.values().size() != b.values().size())
    return false;
  for (std::size_t i = 0; i < a.nodes().size(); ++i) {
    const InteractionMesh::Node &x = a.nodes()[i], &y = b.nodes()[i];
    if (x.first_child != y.first_child || x.vertex_offset != y.vertex_offset ||
        x.vertex_count != y.vertex_count || x.depth != y.depth || x.root != y.root ||
        x.samples != y.samples ||
        std::memcmp(&x.flux_correction, &y.flux_correction, sizeof(float)) != 0)
      return false;
  }
  const auto bytes_equal = [](auto p, auto q) {
    return std::memcmp(p.data(), q.data(), p.size_bytes()) == 0;
  };
  if (!bytes_equal(a.node_vertices(), b.node_vertices()) || !bytes_equal(a.values(), b.values()))
    return false;
  for (std::size_t i = 0; i < a.positions().size(); ++i)
    if (std::memcmp(a.positions()[i].data(), b.positions()[i].data(), 3 * sizeof(double)) != 0)
      return false;
  return true;
}

// The scene as loaded from its file: the state's copy without what add and move appended.
Scene scene_as_loaded(const ImState& state) {
  Scene scene = state.prepared().scene();
  scene.surfaces.resize(scene.surfaces.size() -
                        static_cast<std::size_t>(state.prepared().added_surface_count()));
  scene.layers.resize(scene.layers.size() -
                      static_cast<std::size_t>(state.prepared().added_layer_count()));
  scene.materials.resize(scene.materials.size() -
                         static_cast<std::size_t>(state.prepared().added_material_count()));
  return scene;
}

// Surfaces that add and move appended, each with its layer's name and its material, so that
// add_surfaces on the state rebuilt from the scene file appends them again in the same order
// (the same surface, layer and material indices).
void write_added_surfaces(StateWriter& w, const ImState& state) {
  const Scene& scene = state.prepared().scene();
  const auto added = static_cast<std::size_t>(state.prepared().added_surface_count());
  w.u64(added);
  for (std::size_t i = scene.surfaces.size() - added; i < scene.surfaces.size(); ++i) {
    const InputSurface& s = scene.surfaces[i];
    state_io::write_surface_geometry(w, s);
    w.text(s.origin);
    w.text(scene.layers.at(static_cast<std::size_t>(s.layer)).name);
    const Material& m = scene.materials.at(static_cast<std::size_t>(s.material));
    w.text(m.name);
    w.f64s(m.reflectance);
    w.f64(m.exitance_lm_m2);
    w.boolean(m.portal);
    w.f64(m.transmittance);
  }
}

void read_added_surfaces(StateReader& in, ImState& state) {
  const std::size_t added = in.count(64);
  if (added == 0) return;
  std::vector<InputSurface> surfaces(added);
  std::vector<Layer> layers(added);
  std::vector<Material> materials(added);
  for (std::size_t i = 0; i < added; ++i) {
    InputSurface& s = surfaces[i];
    state_io::read_surface_geometry(in, s);
    s.origin = in.text();
    layers[i].name = in.text();
    Material& m = materials[i];
    m.name = in.text();
    m.reflectance = in.f64s();
    m.exitance_lm_m2 = in.f64();
    m.portal = in.boolean();
    m.transmittance = in.f64();
    if (m.reflectance.empty() || s.vertices.size() < 3 || s.convex_pieces.empty())
      in.corrupt(fmt::format("added surface {} is incomplete", i));
    s.layer = static_cast<int>(i);
    s.material = static_cast<int>(i);
  }
  try {
    state.add_surfaces(surfaces, layers, materials);
  } catch (const std::invalid_argument& e) {
    in.corrupt(fmt::format("added surfaces: {}", e.what()));
  }
}

// The kept sky views (sky_view_cache.hpp): present or not, then per surface its points' views.
void write_sky_views(StateWriter& w, const ImState& state) {
  const SkyViewCache* views = state.sky_views();
  w.boolean(views != nullptr);
  if (views == nullptr) return;
  const std::vector<int> surfaces = views->surfaces();
  w.u64(surfaces.size());
  for (int s : surfaces) {
    // In a fixed order (the map's is not), so that a state saved again gives the same bytes.
    std::vector<const SkyViewCache::Views::value_type*> v;
    for (const auto& entry : *views->views(s)) v.push_back(&entry);
    const auto coordinates = [](const SkyViewCache::Key& k) {
      return std::array<double, 6>{k.point.x(),  k.point.y(),  k.point.z(),
                                   k.normal.x(), k.normal.y(), k.normal.z()};
    };
    std::sort(v.begin(), v.end(), [&](const auto* a, const auto* b) {
      return coordinates(a->first) < coordinates(b->first);
    });
    w.i32(s);
    w.u64(v.size());
    for (const auto* entry : v) {
      const SkyViewCache::Key& key = entry->first;
      const std::vector<SkyViewPiece>& pieces = entry->second;
      for (int k = 0; k < 3; ++k) w.f64(key.point[k]);
      for (int k = 0; k < 3; ++k) w.f64(key.normal[k]);
      w.u64(pieces.size());
      for (const SkyViewPiece& piece : pieces) {
        w.u32(piece.code);
        w.f32(piece.weight_sr);
      }
    }
  }
}

void read_sky_views(StateReader& in, ImState& state) {
  const bool kept = in.boolean();
  state.set_keep_sky_views(kept);
  if (!kept) return;
  SkyViewCache& views = *state.sky_views();
  const std::size_t surfaces = in.count(12);
  for (std::size_t i = 0; i < surfaces; ++i) {
    const int s = in.i32();
    if (s < 0 || static_cast<std::size_t>(s) >= state.prepared().receivers().size())
      in.corrupt(fmt::format("sky views of surface {}, the state has {}", s,
                             state.prepared().receivers().size()));
    SkyViewCache::Shard& shard = views.shard(s);
    const std::size_t n = in.count(56);
    for (std::size_t j = 0; j < n; ++j) {
      SkyViewCache::Key key;
      for (int k = 0; k < 3; ++k) key.point[k] = in.f64();
      for (int k = 0; k < 3; ++k) key.normal[k] = in.f64();
      std::vector<SkyViewPiece> pieces(in.count(8));
      for (SkyViewPiece& piece : pieces) {
        piece.code = in.u32();
        piece.weight_sr = in.f32();
      }
      if (views.record(shard, key, std::move(pieces)) == nullptr)
        in.corrupt(fmt::format("sky views of surface {}: a point twice, or more than {} pieces", s,
                               SkyViewCache::kDefaultMaxPieces));
    }
  }
}

void write_payload(StateWriter& w, const ImState& state, const ShootingOptions& options,
                   const std::vector<std::string>& changes) {
  const Scene& scene = state.prepared().scene();
  w.u32(tag("SCEN"));
  w.text(std::filesystem::absolute(scene.source_path).lexically_normal().string());
  w.text(scene.name);
  state_io::write_fingerprint(w, state_io::fingerprint(scene_as_loaded(state)));

  w.u32(tag("SETT"));
  state_io::write_settings(w, state.prepared().settings(), options);

  w.u32(tag("HIST"));
  w.u64(changes.size());
  for (const std::string& c : changes) w.text(c);

  w.u32(tag("ADDS"));
  write_added_surfaces(w, state);

  w.u32(tag("RECV"));
  w.i32(state.prepared().bands());
  w.u64(state.prepared().receivers().size());
  for (const ReceiverSurface& r : state.prepared().receivers()) {
    w.boolean(r.removed);
    w.f64s(r.reflectance);
    w.f64s(r.exitance_lm_m2);
  }

  w.u32(tag("LAYR"));
  w.u64(state.layer_count());
  for (std::size_t l = 0; l < state.layer_count(); ++l)
    state_io::write_layer(w, state.sources(static_cast<int>(l)), state.layer(static_cast<int>(l)));

  w.u32(tag("SKY "));
  state_io::write_sky_spec(w, state.prepared().sky_spec());
  w.boolean(state.prepared().sky() != nullptr);

  const std::size_t surfaces = state.prepared().receivers().size();
  w.u32(tag("RESI"));
  w.u64(state.layer_count() * surfaces);
  for (std::size_t l = 0; l < state.layer_count(); ++l)
    for (std::size_t s = 0; s < surfaces; ++s)
      w.f64(state.residue(static_cast<int>(l), static_cast<int>(s)));
  w.u32(tag("BOOK"));
  w.u64(state.layer_count() * surfaces);
  for (std::size_t l = 0; l < state.layer_count(); ++l)
    for (std::size_t s = 0; s < surfaces; ++s)
      w.f64(state.residual_booking(static_cast<int>(l), static_cast<int>(s)));

  w.u32(tag("MESH"));
  for (std::size_t l = 0; l < state.layer_count(); ++l)
    for (std::size_t s = 0; s < surfaces; ++s) {
      const InteractionMesh* im = state.mesh(static_cast<int>(l), static_cast<int>(s));
      const InteractionMesh* rm = state.residual_mesh(static_cast<int>(l), static_cast<int>(s));
      const bool copy = im && rm && same_mesh(*im, *rm);
      w.u8(static_cast<std::uint8_t>((im ? kHasMesh : 0) | (rm ? kHasResidual : 0) |
                                     (copy ? kResidualIsMesh : 0)));
      if (im) state_io::write_mesh(w, *im);
      if (rm && !copy) state_io::write_mesh(w, *rm);
    }

  w.u32(tag("SKYV"));
  write_sky_views(w, state);

  w.u32(tag("STAT"));
  state_io::write_stats(w, state.stats());
  w.u32(tag("END "));
}

template <typename U>
U header_field(const std::array<char, kHeaderBytes>& h, std::size_t at) {
  U v = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i)
    v = static_cast<U>(v | static_cast<U>(static_cast<unsigned char>(h[at + i])) << (8 * i));
  return v;
}

template <typename U>
void put_field(std::array<char, kHeaderBytes>& h, std::size_t at, U v) {
  for (std::size_t i = 0; i < sizeof(U); ++i)
    h[at + i] = static_cast<char>(static_cast<unsigned char>(v >> (8 * i)));
}

Scene load_scene_of_state(const std::string& file, const std::string& scene_path) {
  try {
    return load_scene(scene_path);
  } catch (const InputError& e) {
    throw InputError(
        fmt::format("{}: cannot load the scene the state was solved for: {}", file, e.what()));
  }
}

void restore(StateReader& in, ImState& state, LoadedState& out) {
  in.expect_tag(tag("HIST"), "changes");
  const std::size_t history = in.count(8);
  for (std::size_t i = 0; i < history; ++i) out.changes.push_back(in.text());

  in.expect_tag(tag("ADDS"), "added surfaces");
  read_added_surfaces(in, state);

  in.expect_tag(tag("RECV"), "receivers");
  const int bands = in.i32();
  if (bands != state.prepared().bands())
    in.corrupt(fmt::format("{} bands, the scene computes {}", bands, state.prepared().bands()));
  const std::size_t surfaces = in.count(17);
  if (surfaces != state.prepared().receivers().size())
    in.corrupt(fmt::format("{} surfaces, the scene has {}", surfaces,
                           state.prepared().receivers().size()));
  bool removed = false;
  for (std::size_t s = 0; s < surfaces; ++s) {
    ReceiverSurface& r = state.scene_for_change().receiver(static_cast<int>(s));
    r.removed = in.boolean();
    removed = removed || r.removed;
    r.reflectance = in.f64s();
    r.exitance_lm_m2 = in.f64s();
    if (r.reflectance.size() != static_cast<std::size_t>(bands) ||
        r.exitance_lm_m2.size() != static_cast<std::size_t>(bands))
      in.corrupt(fmt::format("surface {} has values for the wrong number of bands", s));
  }

  in.expect_tag(tag("LAYR"), "layers");
  const std::size_t layers = in.count(40);
  if (layers != state.layer_count())
    in.corrupt(fmt::format("{} layers, the scene has {}", layers, state.layer_count()));
  for (std::size_t l = 0; l < layers; ++l)
    state_io::read_layer(in, surfaces, bands, state.scene_for_change().layer(static_cast<int>(l)),
                         state.layer(static_cast<int>(l)));
  // Removed surfaces leave the BVH as remove_layer took them out.
  if (removed) state.rebuild_ray_caster();

  in.expect_tag(tag("SKY "), "sky");
  const std::optional<SkySpec> sky = state_io::read_sky_spec(in);
  state.restore_sky(sky, in.boolean());

  in.expect_tag(tag("RESI"), "residues");
  if (in.count(8) != layers * surfaces) in.corrupt("the residues do not match layers x surfaces");
  for (std::size_t l = 0; l < layers; ++l)
    for (std::size_t s = 0; s < surfaces; ++s)
      state.set_residue(static_cast<int>(l), static_cast<int>(s), in.f64());
  in.expect_tag(tag("BOOK"), "energy bookings");
  if (in.count(8) != layers * surfaces)
    in.corrupt("the energy bookings do not match layers x surfaces");
  for (std::size_t l = 0; l < layers; ++l)
    for (std::size_t s = 0; s < surfaces; ++s)
      state.set_residual_booking(static_cast<int>(l), static_cast<int>(s), in.f64());

  in.expect_tag(tag("MESH"), "meshes");
  for (std::size_t l = 0; l < layers; ++l)
    for (std::size_t s = 0; s < surfaces; ++s) {
      const std::uint8_t code = in.u8();
      if (code > 7 || ((code & kResidualIsMesh) && code != 7))
        in.corrupt(fmt::format("mesh flags {}", code));
      const int li = static_cast<int>(l), si = static_cast<int>(s);
      if (code & kHasMesh) state.set_mesh(li, si, state_io::read_mesh(in, bands));
      if (code & kResidualIsMesh)
        state.set_residual_mesh(li, si, std::make_unique<InteractionMesh>(*state.mesh(li, si)));
      else if (code & kHasResidual)
        state.set_residual_mesh(li, si, state_io::read_mesh(in, bands));
    }

  in.expect_tag(tag("SKYV"), "sky views");
  read_sky_views(in, state);

  in.expect_tag(tag("STAT"), "stats");
  state.stats() = state_io::read_stats(in);
  in.expect_tag(tag("END "), "end");
}

}  // namespace

void save_state(const std::filesystem::path& path, const ImState& state,
                const ShootingOptions& options, const std::vector<std::string>& changes) {
  if (state.prepared().settings().method != "im")
    throw InputError(fmt::format(
        "{}: a state can be saved for method \"im\" only (interaction meshes)", path.string()));
  if (state.prepared().scene().source_path.empty())
    throw std::invalid_argument("save_state: the scene was not loaded from a file");
  write_atomically(path, [&](const std::filesystem::path& temp) {
    errno = 0;
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw write_failure(temp);
    std::array<char, kHeaderBytes> header{};
    out.write(header.data(), header.size());
    StateWriter w(&out);
    write_payload(w, state, options, changes);
    const std::uint64_t checksum = w.checksum();  // flushes
    std::memcpy(header.data(), kMagic.data(), kMagic.size());
    put_field<std::uint32_t>(header, 8, kStateFormatVersion);
    put_field<std::uint32_t>(header, 12, 0);
    put_field<std::uint64_t>(header, 16, w.bytes());
    put_field<std::uint64_t>(header, 24, checksum);
    out.seekp(0);
    out.write(header.data(), header.size());
    out.close();
    if (!out) throw write_failure(temp);
  });
}

LoadedState load_state(const std::filesystem::path& path, std::optional<int> threads) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec))
    throw InputError(fmt::format("{}: cannot open the state file", file));
  const std::uint64_t file_bytes = std::filesystem::file_size(path, ec);
  std::array<char, kHeaderBytes> header{};
  in.read(header.data(), header.size());
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got < kMagic.size() || std::memcmp(header.data(), kMagic.data(), kMagic.size()) != 0)
    throw InputError(
        fmt::format("{}: not an imrad state file (written by imrad solve --save-state)", file));
  if (got < kHeaderBytes)
    throw InputError(fmt::format("{}: truncated state file: {} bytes, the header alone has {}",
                                 file, got, kHeaderBytes));
  const auto version = header_field<std::uint32_t>(header, 8);
  if (version != kStateFormatVersion)
    throw InputError(
        fmt::format("{}: state format version {} is not supported (this build reads version {}); "
                    "solve the scene again with this build",
                    file, version, kStateFormatVersion));
  const auto payload = header_field<std::uint64_t>(header, 16);
  const auto checksum = header_field<std::uint64_t>(header, 24);
  if (file_bytes < kHeaderBytes + payload)
    throw InputError(fmt::format("{}: truncated state file: {} bytes, the header promises {}", file,
                                 file_bytes, kHeaderBytes + payload));
  if (file_bytes > kHeaderBytes + payload)
    throw InputError(fmt::format("{}: corrupt state file: {} bytes, the header promises {}", file,
                                 file_bytes, kHeaderBytes + payload));

  StateReader reader(in, payload, file, kHeaderBytes);
  reader.expect_tag(tag("SCEN"), "scene");
  const std::string scene_path = reader.text();
  reader.text();  // the scene's name, for tools that list states
  const state_io::SceneFingerprint saved = state_io::read_fingerprint(reader);

  LoadedState out;
  out.file_bytes = file_bytes;
  out.scene = std::make_unique<Scene>(load_scene_of_state(file, scene_path));
  if (const auto difference =
          state_io::describe_difference(saved, state_io::fingerprint(*out.scene), *out.scene))
    throw InputError(
        fmt::format("{}: the scene changed since the state was saved: {}: {}; solve it again", file,
                    scene_path, *difference));

  reader.expect_tag(tag("SETT"), "settings");
  SolverSettings settings;
  state_io::read_settings(reader, settings, out.options);
  if (settings.method != "im") reader.corrupt(fmt::format("method '{}'", settings.method));
  if (threads) settings.threads = *threads;
  out.state = std::make_unique<ImState>(*out.scene, settings);
  restore(reader, *out.state, out);
  reader.finish(checksum);
  return out;
}

}  // namespace imrad
