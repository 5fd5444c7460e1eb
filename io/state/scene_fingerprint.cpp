#include "io/state/scene_fingerprint.hpp"

#include <fmt/format.h>

#include "io/state/state_parts.hpp"

namespace imrad::state_io {
namespace {

template <typename Fill>
std::uint64_t hash_of(Fill fill) {
  StateWriter w(nullptr, 4096);
  fill(w);
  return w.checksum();
}

void write_hashes(StateWriter& out, const std::vector<std::uint64_t>& hashes) {
  out.u64(hashes.size());
  for (std::uint64_t h : hashes) out.u64(h);
}

std::vector<std::uint64_t> read_hashes(StateReader& in) {
  std::vector<std::uint64_t> hashes(in.count(8));
  for (std::uint64_t& h : hashes) h = in.u64();
  return hashes;
}

// First index where two lists differ (the shorter length when one is a prefix), or -1.
long first_difference(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i)
    if (a[i] != b[i]) return static_cast<long>(i);
  return a.size() == b.size() ? -1 : static_cast<long>(n);
}

}  // namespace

SceneFingerprint fingerprint(const Scene& scene) {
  SceneFingerprint f;
  f.spectrum = hash_of([&](StateWriter& w) {
    w.f64s(scene.spectrum.bands_nm);
    w.f64s(scene.spectrum.photopic_weights);
    w.boolean(scene.spectrum.declared);
  });
  f.layers = hash_of([&](StateWriter& w) {
    w.u64(scene.layers.size());
    for (const Layer& l : scene.layers) w.text(l.name);
  });
  f.sky = hash_of([&](StateWriter& w) { write_sky_spec(w, scene.sky); });
  for (const Material& m : scene.materials)
    f.materials.push_back(hash_of([&](StateWriter& w) {
      w.text(m.name);
      w.f64s(m.reflectance);
      w.f64(m.exitance_lm_m2);
      w.boolean(m.portal);
      w.f64(m.transmittance);
    }));
  for (const InputSurface& s : scene.surfaces)
    f.surfaces.push_back(hash_of([&](StateWriter& w) {
      write_surface_geometry(w, s);
      w.i32(s.layer);
      w.i32(s.material);
    }));
  for (const Luminaire& l : scene.luminaires)
    f.luminaires.push_back(hash_of([&](StateWriter& w) {
      w.text(l.name);
      w.i32(l.layer);
      write_photometry(w, l.photometry);
      w.vec3(l.position);
      w.vec3(l.aim);
      w.f64(l.spin_deg);
      w.boolean(l.lumens.has_value());
      w.f64(l.lumens.value_or(0.0));
      w.text(l.spectrum_name);
      w.f64s(l.spectrum);
    }));
  return f;
}

void write_fingerprint(StateWriter& out, const SceneFingerprint& f) {
  out.u64(f.spectrum);
  out.u64(f.layers);
  out.u64(f.sky);
  write_hashes(out, f.materials);
  write_hashes(out, f.surfaces);
  write_hashes(out, f.luminaires);
}

SceneFingerprint read_fingerprint(StateReader& in) {
  SceneFingerprint f;
  f.spectrum = in.u64();
  f.layers = in.u64();
  f.sky = in.u64();
  f.materials = read_hashes(in);
  f.surfaces = read_hashes(in);
  f.luminaires = read_hashes(in);
  return f;
}

std::optional<std::string> describe_difference(const SceneFingerprint& saved,
                                               const SceneFingerprint& now, const Scene& scene) {
  if (saved.spectrum != now.spectrum) return std::string("the spectrum (bands) differs");
  if (saved.layers != now.layers) return std::string("the layers differ (names or order)");
  if (saved.materials.size() != now.materials.size())
    return fmt::format("it has {} materials, the state {}", now.materials.size(),
                       saved.materials.size());
  if (const long i = first_difference(saved.materials, now.materials); i >= 0)
    return fmt::format("material '{}' differs", scene.materials[static_cast<std::size_t>(i)].name);
  if (saved.surfaces.size() != now.surfaces.size())
    return fmt::format("it has {} surfaces, the state {}", now.surfaces.size(),
                       saved.surfaces.size());
  if (const long i = first_difference(saved.surfaces, now.surfaces); i >= 0)
    return fmt::format("surface {} differs (geometry, layer or material)",
                       scene.surfaces[static_cast<std::size_t>(i)].origin);
  if (saved.luminaires.size() != now.luminaires.size())
    return fmt::format("it has {} luminaires, the state {}", now.luminaires.size(),
                       saved.luminaires.size());
  if (const long i = first_difference(saved.luminaires, now.luminaires); i >= 0) {
    const Luminaire& l = scene.luminaires[static_cast<std::size_t>(i)];
    return fmt::format("luminaire '{}' differs (photometry {}, position, aim, lumens or spectrum)",
                       l.name, l.photometry_source);
  }
  if (saved.sky != now.sky) return std::string("the sky differs");
  return std::nullopt;
}

}  // namespace imrad::state_io
