// summarize_scene: the few lines `imrad check` prints about a valid scene.
#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "io/scene/scene_loader.hpp"

namespace imrad {
namespace {

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& part : parts) {
    if (!out.empty()) out += ", ";
    out += part;
  }
  return out;
}

std::string plural(std::size_t count, const char* noun) {
  return fmt::format("{} {}{}", count, noun, count == 1 ? "" : "s");
}

std::string per_band(const std::vector<double>& values) {
  if (values.empty()) return "-";
  if (std::all_of(values.begin(), values.end(), [&](double v) { return v == values.front(); }))
    return fmt::format("{}", values.front());
  std::vector<std::string> parts;
  for (double v : values) parts.push_back(fmt::format("{}", v));
  return fmt::format("[{}]", join(parts));
}

std::string material_line(const Material& material) {
  std::vector<std::string> traits;
  if (material.portal) {
    traits.push_back(fmt::format("portal, transmittance {}", material.transmittance));
  } else {
    traits.push_back(fmt::format("reflectance {}", per_band(material.reflectance)));
  }
  if (material.exitance_lm_m2 > 0.0)
    traits.push_back(fmt::format("{} lm/m²", material.exitance_lm_m2));
  return fmt::format("{} ({})", material.name, join(traits));
}

std::string sun_text(const SunSpec& sun) {
  const std::string where =
      sun.by_position
          ? fmt::format("at {} (latitude {}°, longitude {}°, UTC{:+})", sun.datetime,
                        sun.latitude_deg, sun.longitude_deg, sun.utc_offset_h)
          : fmt::format("at altitude {}°, azimuth {}°", sun.altitude_deg, sun.azimuth_deg);
  return fmt::format("sun {} ({} lx normal)", where, sun.direct_normal_lux);
}

}  // namespace

std::string summarize_scene(const Scene& scene, std::size_t changes) {
  std::string out = fmt::format("scene '{}' ({})\n", scene.name, scene.source_path);

  std::size_t pieces = 0;
  double area_m2 = 0.0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  std::vector<std::size_t> surfaces_per_layer(scene.layers.size(), 0);
  std::vector<std::size_t> luminaires_per_layer(scene.layers.size(), 0);
  for (const InputSurface& surface : scene.surfaces) {
    pieces += surface.convex_pieces.size();
    area_m2 += surface.area_m2;
    for (const Vec3& p : surface.vertices) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    ++surfaces_per_layer[static_cast<std::size_t>(surface.layer)];
  }
  for (const Luminaire& luminaire : scene.luminaires)
    ++luminaires_per_layer[static_cast<std::size_t>(luminaire.layer)];
  out += fmt::format("surfaces: {} in {}, total area {:.6g} m²\n",
                     plural(scene.surfaces.size(), "input surface"), plural(pieces, "convex piece"),
                     area_m2);

  std::vector<std::string> layers;
  for (std::size_t i = 0; i < scene.layers.size(); ++i) {
    std::vector<std::string> content;
    if (surfaces_per_layer[i] > 0) content.push_back(plural(surfaces_per_layer[i], "surface"));
    if (luminaires_per_layer[i] > 0)
      content.push_back(plural(luminaires_per_layer[i], "luminaire"));
    if (scene.sky && scene.layers[i].name == scene.sky->sky_layer) content.emplace_back("sky");
    if (scene.sky && scene.layers[i].name == scene.sky->sun_layer) content.emplace_back("sun");
    layers.push_back(fmt::format("{} ({})", scene.layers[i].name, join(content)));
  }
  out += fmt::format("layers: {}\n", layers.empty() ? "none" : join(layers));

  double known_lm = 0.0;
  std::size_t unknown = 0;
  for (const Luminaire& luminaire : scene.luminaires) {
    if (luminaire.lumens)
      known_lm += *luminaire.lumens;
    else
      ++unknown;
  }
  std::string luminaires = fmt::format("luminaires: {}", scene.luminaires.size());
  if (scene.luminaires.size() > unknown) luminaires += fmt::format(", total {:.6g} lm", known_lm);
  if (unknown > 0)
    luminaires += fmt::format(" ({} with the file's own flux)", plural(unknown, "luminaire"));
  out += luminaires + "\n";

  std::vector<std::string> materials;
  for (const Material& material : scene.materials) materials.push_back(material_line(material));
  out += fmt::format("materials: {}\n", materials.empty() ? "none" : join(materials));

  if (!scene.surfaces.empty())
    out += fmt::format("bounding box: [{:.6g}, {:.6g}, {:.6g}] to [{:.6g}, {:.6g}, {:.6g}] m\n",
                       lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z());

  if (scene.spectrum.declared) {
    std::vector<std::string> bands;
    for (double nm : scene.spectrum.bands_nm) bands.push_back(fmt::format("{}", nm));
    out += fmt::format("spectrum: {} ({} nm)\n", plural(bands.size(), "band"), join(bands));
  } else {
    out += "spectrum: grey (one band)\n";
  }

  if (scene.sky) {
    const SkySpec& sky = *scene.sky;
    const std::string type = sky.type_name == std::to_string(sky.type)
                                 ? fmt::format("CIE standard sky type {}", sky.type)
                                 : fmt::format("{} (type {})", sky.type_name, sky.type);
    std::string line = fmt::format("sky: {}, {} lx diffuse horizontal, ground reflectance {}", type,
                                   sky.diffuse_horizontal_lux, sky.ground_reflectance);
    if (sky.sun) line += fmt::format(", {}", sun_text(*sky.sun));
    out += line + "\n";
  } else {
    out += "sky: none\n";
  }

  std::vector<std::string> grids;
  for (const GridSpec& grid : scene.grids)
    grids.push_back(fmt::format("{} ({} × {})", grid.name, grid.nu, grid.nv));
  out += fmt::format("grids: {}\n", grids.empty() ? "none" : join(grids));
  out += fmt::format("solver: {}, relative_error {}, convergence {}; changes: {}\n",
                     scene.solver.method, scene.solver.relative_error, scene.solver.convergence,
                     changes);
  return out;
}

}  // namespace imrad
