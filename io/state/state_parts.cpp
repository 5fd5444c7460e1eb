#include "io/state/state_parts.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "solver/scene/solver_settings_table.hpp"

namespace imrad::state_io {
namespace {

void write_sun(StateWriter& w, const SunSpec& s) {
  w.boolean(s.by_position);
  w.f64(s.altitude_deg);
  w.f64(s.azimuth_deg);
  w.f64(s.latitude_deg);
  w.f64(s.longitude_deg);
  w.f64(s.utc_offset_h);
  w.text(s.datetime);
  w.f64(s.direct_normal_lux);
}

SunSpec read_sun(StateReader& r) {
  SunSpec s;
  s.by_position = r.boolean();
  s.altitude_deg = r.f64();
  s.azimuth_deg = r.f64();
  s.latitude_deg = r.f64();
  s.longitude_deg = r.f64();
  s.utc_offset_h = r.f64();
  s.datetime = r.text();
  s.direct_normal_lux = r.f64();
  return s;
}

void write_double_map(StateWriter& w, const std::map<std::string, double>& m) {
  w.u64(m.size());
  for (const auto& [key, value] : m) {
    w.text(key);
    w.f64(value);
  }
}

std::map<std::string, double> read_double_map(StateReader& r) {
  std::map<std::string, double> m;
  const std::size_t n = r.count(16);
  for (std::size_t i = 0; i < n; ++i) {
    std::string key = r.text();
    m[std::move(key)] = r.f64();
  }
  return m;
}

std::vector<double> read_bands(StateReader& r, int bands, const char* what) {
  std::vector<double> v = r.f64s();
  if (v.size() != static_cast<std::size_t>(bands))
    r.corrupt(fmt::format("{} has {} bands, the scene {}", what, v.size(), bands));
  return v;
}

}  // namespace

void write_photometry(StateWriter& w, const PhotometricData& d) {
  w.f64s(d.c_deg);
  w.f64s(d.gamma_deg);
  w.f64s(d.candela);
  w.f64(d.declared_lumens);
  w.text(d.description);
}

PhotometricData read_photometry(StateReader& r) {
  PhotometricData d;
  d.c_deg = r.f64s();
  d.gamma_deg = r.f64s();
  d.candela = r.f64s();
  d.declared_lumens = r.f64();
  d.description = r.text();
  return d;
}

// The solver settings table's fields kept in states (in_state), in its order; then the
// shooting options.
void write_settings(StateWriter& out, const SolverSettings& s, const ShootingOptions& o) {
  for (const SolverSettingInfo& info : solver_setting_table()) {
    if (!info.in_state) continue;
    std::visit(
        [&](auto member) {
          using T = std::decay_t<decltype(s.*member)>;
          if constexpr (std::is_same_v<T, std::string>)
            out.text(s.*member);
          else if constexpr (std::is_same_v<T, double>)
            out.f64(s.*member);
          else if constexpr (std::is_same_v<T, int>)
            out.i32(s.*member);
          else
            out.u32(s.*member);
        },
        info.member);
  }
  out.f64(o.coarsest_threshold);
  out.boolean(o.multigrid);
  out.boolean(o.final_sweep);
  out.i32(o.stall_iterations);
  out.boolean(o.delta_propagation);
  out.boolean(o.shaft_reshoots);
}

void read_settings(StateReader& in, SolverSettings& s, ShootingOptions& o) {
  for (const SolverSettingInfo& info : solver_setting_table()) {
    if (!info.in_state) continue;
    std::visit(
        [&](auto member) {
          using T = std::decay_t<decltype(s.*member)>;
          if constexpr (std::is_same_v<T, std::string>)
            s.*member = in.text();
          else if constexpr (std::is_same_v<T, double>)
            s.*member = in.f64();
          else if constexpr (std::is_same_v<T, int>)
            s.*member = in.i32();
          else
            s.*member = in.u32();
        },
        info.member);
  }
  o.coarsest_threshold = in.f64();
  o.multigrid = in.boolean();
  o.final_sweep = in.boolean();
  o.stall_iterations = in.i32();
  o.delta_propagation = in.boolean();
  o.shaft_reshoots = in.boolean();
  // A state's settings are checked as the scene's are (threads and samples may be 0 there).
  for (const SolverSettingInfo& info : solver_setting_table()) {
    if (!info.in_state || info.is_text()) continue;
    const double value = std::visit(
        [&](auto member) -> double {
          using T = std::decay_t<decltype(s.*member)>;
          if constexpr (std::is_same_v<T, std::string>)
            return 0.0;
          else
            return static_cast<double>(s.*member);
        },
        info.member);
    if (!info.range.contains(value) && !(info.is_integer() && value == 0.0))
      in.corrupt(fmt::format("solver setting {} out of range", info.key));
  }
}

void write_sky_spec(StateWriter& out, const std::optional<SkySpec>& spec) {
  out.boolean(spec.has_value());
  if (!spec) return;
  out.i32(spec->type);
  out.text(spec->type_name);
  out.f64(spec->diffuse_horizontal_lux);
  out.boolean(spec->sun.has_value());
  if (spec->sun) write_sun(out, *spec->sun);
  out.f64(spec->ground_reflectance);
  out.text(spec->sky_layer);
  out.text(spec->sun_layer);
}

std::optional<SkySpec> read_sky_spec(StateReader& in) {
  if (!in.boolean()) return std::nullopt;
  SkySpec s;
  s.type = in.i32();
  if (s.type < -1 || s.type > 15) in.corrupt(fmt::format("sky type {}", s.type));
  s.type_name = in.text();
  s.diffuse_horizontal_lux = in.f64();
  if (in.boolean()) s.sun = read_sun(in);
  s.ground_reflectance = in.f64();
  s.sky_layer = in.text();
  s.sun_layer = in.text();
  return s;
}

void write_layer(StateWriter& out, const LayerSources& sources, const LayerRecord& layer) {
  out.i32s(sources.surfaces);
  out.u64(sources.luminaires.size());
  for (const LuminaireEmitter& e : sources.luminaires) {
    const PointLuminaire& p = e.luminaire;
    out.vec3(p.position);
    out.vec3(p.frame.nadir());
    out.vec3(p.frame.c0());
    out.vec3(p.frame.c90());
    write_photometry(out, p.distribution.data());
    out.f64(p.distribution.total_flux_lm());
    out.f64(p.distribution.max_candela());
    out.f64(p.max_lit_gamma_deg);
    out.f64s(e.band_factors);
    out.text(e.name);
    out.boolean(e.lumens.has_value());
    out.f64(e.lumens.value_or(0.0));
    out.f64(e.spin_deg);
  }
  out.f64(sources.source_flux_lm);
  out.boolean(layer.sources_shot);
  out.i32(layer.shots);
  out.f64(layer.last_threshold);
  out.f64(layer.sent_flux_lm);
  out.f64(layer.raw_received_lm);
  out.f64(layer.received_lm);
  out.f64(layer.abs_raw_received_lm);
  out.f64(layer.escaped_lm);
  out.f64(layer.booked_sent_lm);
  out.f64(layer.booked_escaped_lm);
  out.f64(layer.booking);
  out.boolean(sources.reflects);
  out.u8(static_cast<std::uint8_t>(sources.natural));
}

void read_layer(StateReader& in, std::size_t surfaces, int bands, LayerSources& sources,
                LayerRecord& layer) {
  sources = LayerSources{};
  layer = LayerRecord{};
  sources.surfaces = in.i32s();
  for (std::int32_t s : sources.surfaces)
    if (s < 0 || static_cast<std::size_t>(s) >= surfaces)
      in.corrupt(fmt::format("surface index {}", s));
  const std::size_t luminaires = in.count(100);
  for (std::size_t k = 0; k < luminaires; ++k) {
    const Vec3 position = in.vec3();
    const Vec3 nadir = in.vec3(), c0 = in.vec3(), c90 = in.vec3();
    PhotometricData data = read_photometry(in);
    const double flux_lm = in.f64();
    const double max_candela = in.f64();
    const double max_lit_gamma_deg = in.f64();
    try {
      LuminaireEmitter e{
          PointLuminaire{position, LuminaireFrame::from_axes(nadir, c0, c90),
                         IntensityDistribution::from_parts(std::move(data), flux_lm, max_candela),
                         max_lit_gamma_deg},
          {},
          {},
          {},
          0.0};
      sources.luminaires.push_back(std::move(e));
    } catch (const std::invalid_argument& error) {
      in.corrupt(fmt::format("luminaire {}: {}", k, error.what()));
    }
    LuminaireEmitter& e = sources.luminaires.back();
    e.band_factors = read_bands(in, bands, "a luminaire spectrum");
    e.name = in.text();
    const bool has_lumens = in.boolean();
    const double lumens = in.f64();
    if (has_lumens) e.lumens = lumens;
    e.spin_deg = in.f64();
  }
  sources.source_flux_lm = in.f64();
  layer.sources_shot = in.boolean();
  layer.shots = in.i32();
  layer.last_threshold = in.f64();
  layer.sent_flux_lm = in.f64();
  layer.raw_received_lm = in.f64();
  layer.received_lm = in.f64();
  layer.abs_raw_received_lm = in.f64();
  layer.escaped_lm = in.f64();
  layer.booked_sent_lm = in.f64();
  layer.booked_escaped_lm = in.f64();
  layer.booking = in.f64();
  sources.reflects = in.boolean();
  const std::uint8_t natural = in.u8();
  if (natural > 2) in.corrupt(fmt::format("natural light part {}", natural));
  sources.natural = static_cast<NaturalPart>(natural);
}

void write_mesh(StateWriter& out, const InteractionMesh& mesh) {
  out.i32(mesh.band_count());
  out.vec3(mesh.normal());
  out.u64(mesh.root_count());
  out.u64(mesh.sample_points());
  out.u64(mesh.nodes().size());
  for (const InteractionMesh::Node& n : mesh.nodes()) {
    out.i32(n.first_child);
    out.i32(n.vertex_offset);
    out.u16(n.vertex_count);
    out.u8(n.depth);
    out.u8(n.root);
    out.u16(n.samples);
    out.f32(n.flux_correction);
  }
  out.i32s(mesh.node_vertices());
  out.vec3s(mesh.positions());
  out.f32s(mesh.values());
}

std::unique_ptr<InteractionMesh> read_mesh(StateReader& in, int bands) {
  const int band_count = in.i32();
  if (band_count != bands)
    in.corrupt(fmt::format("a mesh of {} bands in a state of {}", band_count, bands));
  const Vec3 normal = in.vec3();
  const std::uint64_t roots = in.u64();
  const std::uint64_t sample_points = in.u64();
  std::vector<InteractionMesh::Node> nodes(in.count(16));
  for (InteractionMesh::Node& n : nodes) {
    n.first_child = in.i32();
    n.vertex_offset = in.i32();
    n.vertex_count = in.u16();
    n.depth = in.u8();
    n.root = in.u8();
    n.samples = in.u16();
    n.flux_correction = in.f32();
  }
  std::vector<std::int32_t> node_vertices = in.i32s();
  std::vector<Vec3> positions = in.vec3s();
  std::vector<float> values = in.f32s();

  // The queries index with these without checks: a damaged mesh must stop here.
  if (roots > nodes.size() || roots > 256) in.corrupt(fmt::format("a mesh with {} roots", roots));
  if (values.size() != positions.size() * static_cast<std::size_t>(bands))
    in.corrupt("a mesh's values do not match its vertices");
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const InteractionMesh::Node& n = nodes[i];
    const bool children_ok =
        n.first_child == -1 || (n.first_child > static_cast<std::int32_t>(i) &&
                                static_cast<std::size_t>(n.first_child) + 1 < nodes.size());
    if (!children_ok || n.vertex_offset < 0 || n.vertex_count < 3 ||
        static_cast<std::size_t>(n.vertex_offset) + n.vertex_count > node_vertices.size() ||
        n.root >= roots)
      in.corrupt(fmt::format("mesh node {} is inconsistent", i));
  }
  for (std::int32_t v : node_vertices)
    if (v < 0 || static_cast<std::size_t>(v) >= positions.size())
      in.corrupt(fmt::format("a mesh vertex index {} of {}", v, positions.size()));
  if (!std::isfinite(normal.x()) || !std::isfinite(normal.y()) || !std::isfinite(normal.z()))
    in.corrupt("a mesh normal is not finite");
  return std::make_unique<InteractionMesh>(band_count, normal, static_cast<std::size_t>(roots),
                                           std::move(nodes), std::move(node_vertices),
                                           std::move(positions), std::move(values), sample_points);
}

void write_stats(StateWriter& out, const Stats& s) {
  out.text(s.method);
  out.i32(s.input_surfaces);
  out.i32(s.convex_pieces);
  out.i32(s.layers);
  out.i32(s.bands_computed);
  out.i32(s.iterations);
  out.f64(s.convergence_ratio);
  out.text(s.stop_reason);
  write_double_map(out, s.wall_s);
  for (std::uint64_t v : {s.rays_cast, s.patches, s.leaf_patches, s.sample_points,
                          s.illuminance_evaluations, s.interaction_meshes, s.links})
    out.u64(v);
  const MemoryBytes& m = s.memory_bytes;
  for (std::uint64_t v :
       {m.patches, m.samples, m.meshes, m.links, m.acceleration_structure, m.sky_views})
    out.u64(v);
  out.u64(s.peak_rss_bytes);
  const SkippedWork& k = s.skipped;
  for (std::uint64_t v : {k.culled_pairs, k.unoccluded_pairs, k.receivers_facing_away,
                          k.bands_collapsed, k.natural_light_pairs, k.sky_closed_scene})
    out.u64(v);
  write_double_map(out, s.energy_lm);
  out.u64(s.per_layer.size());
  for (const auto& [layer, counters] : s.per_layer) {
    out.text(layer);
    write_double_map(out, counters);
  }
  out.u64(s.changes.size());
  for (const ChangeStats& c : s.changes) {
    out.text(c.op);
    out.f64(c.correction_s);
    out.f64(c.propagation_s);
    out.i32(c.iterations);
    out.i32(c.meshes_recomputed);
    out.i32(c.meshes_scaled);
    out.i32(c.delta_shots);
  }
}

Stats read_stats(StateReader& in) {
  Stats s;
  s.method = in.text();
  s.input_surfaces = in.i32();
  s.convex_pieces = in.i32();
  s.layers = in.i32();
  s.bands_computed = in.i32();
  s.iterations = in.i32();
  s.convergence_ratio = in.f64();
  s.stop_reason = in.text();
  s.wall_s = read_double_map(in);
  for (std::uint64_t* v : {&s.rays_cast, &s.patches, &s.leaf_patches, &s.sample_points,
                           &s.illuminance_evaluations, &s.interaction_meshes, &s.links})
    *v = in.u64();
  MemoryBytes& m = s.memory_bytes;
  for (std::uint64_t* v :
       {&m.patches, &m.samples, &m.meshes, &m.links, &m.acceleration_structure, &m.sky_views})
    *v = in.u64();
  s.peak_rss_bytes = in.u64();
  SkippedWork& k = s.skipped;
  for (std::uint64_t* v : {&k.culled_pairs, &k.unoccluded_pairs, &k.receivers_facing_away,
                           &k.bands_collapsed, &k.natural_light_pairs, &k.sky_closed_scene})
    *v = in.u64();
  s.energy_lm = read_double_map(in);
  const std::size_t layers = in.count(16);
  for (std::size_t i = 0; i < layers; ++i) {
    std::string layer = in.text();
    s.per_layer[std::move(layer)] = read_double_map(in);
  }
  const std::size_t changes = in.count(40);
  for (std::size_t i = 0; i < changes; ++i) {
    ChangeStats c;
    c.op = in.text();
    c.correction_s = in.f64();
    c.propagation_s = in.f64();
    c.iterations = in.i32();
    c.meshes_recomputed = in.i32();
    c.meshes_scaled = in.i32();
    c.delta_shots = in.i32();
    s.changes.push_back(std::move(c));
  }
  return s;
}

void write_surface_geometry(StateWriter& out, const InputSurface& s) {
  out.vec3s(s.vertices);
  out.vec3(s.normal);
  out.f64(s.area_m2);
  out.u64(s.convex_pieces.size());
  for (const auto& piece : s.convex_pieces) out.vec3s(piece);
}

void read_surface_geometry(StateReader& in, InputSurface& s) {
  s.vertices = in.vec3s();
  s.normal = in.vec3();
  s.area_m2 = in.f64();
  s.convex_pieces.resize(in.count(8));
  for (auto& piece : s.convex_pieces) piece = in.vec3s();
}

}  // namespace imrad::state_io
