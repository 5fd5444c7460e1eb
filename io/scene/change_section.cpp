// The "changes" section: dynamic changes applied in order after convergence (SPEC.md §2).
// Names are checked against the scene as it stands after the earlier changes (an added layer
// can be moved, a removed one cannot be changed).
#include <fmt/format.h>

#include <map>

#include "io/scene/change_parser.hpp"
#include "io/scene/geometry_builder.hpp"
#include "io/scene/scene_sections.hpp"

namespace imrad::scene_io {
namespace {

struct LayerState {
  bool surfaces = false;
  bool emits = false;  // luminaires, luminous surfaces, sky or sun
};

class ChangeChecker {
 public:
  ChangeChecker(const LoadContext& context, const Scene& scene) : context_(context), scene_(scene) {
    for (const InputSurface& surface : scene.surfaces) {
      LayerState& state = layers_[scene.layers[static_cast<std::size_t>(surface.layer)].name];
      state.surfaces = true;
      state.emits |=
          scene.materials[static_cast<std::size_t>(surface.material)].exitance_lm_m2 > 0.0;
    }
    for (const Luminaire& luminaire : scene.luminaires) {
      const std::string& layer = scene.layers[static_cast<std::size_t>(luminaire.layer)].name;
      layers_[layer].emits = true;
      luminaires_[luminaire.name] = layer;
    }
    if (scene.sky) {
      layers_[scene.sky->sky_layer].emits = true;
      layers_[scene.sky->sun_layer].emits = true;
      sky_ = scene.sky;
    }
  }

  void set_replaying(bool on) { replaying_ = on; }

  ChangeSpec parse(const JsonRef& node) {
    node.expect_object();
    ChangeSpec change;
    change.json_path = node.pointer();
    change.raw_json = node.json().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    const JsonRef op = node.at("op");
    change.op = op.is_string() ? op.string() : std::string();
    if (change.op == "set_reflectance") {
      node.check_keys({"op", "layer", "value"});
      change.layer = surface_layer(node);
      change.values = parse_reflectance(node.at("value"), scene_.band_count());
    } else if (change.op == "scale_flux") {
      node.check_keys({"op", "layer", "factor"});
      change.layer = layer(node);
      if (!layers_.at(change.layer).emits)
        node.at("layer").fail(
            fmt::format("layer '{}' emits no light (no luminaire, luminous "
                        "surface, sky or sun)",
                        change.layer));
      change.values = {node.at("factor").number(Range::at_least(0.0))};
    } else if (change.op == "set_spectrum") {
      node.check_keys({"op", "luminaire", "spectrum"});
      change.luminaire = luminaire(node);
      SourceSpectrum spectrum = parse_source_spectrum(node.at("spectrum"), scene_.spectrum);
      change.text = std::move(spectrum.name);
      change.values = std::move(spectrum.values);
    } else if (change.op == "set_photometry") {
      node.check_keys({"op", "luminaire", "photometry"});
      change.luminaire = luminaire(node);
      if (replaying_) return change;  // no effect on later names; its file may be gone
      PhotometryChoice photometry = parse_photometry(node.at("photometry"), context_);
      change.photometry = std::move(photometry.data);
      change.text = std::move(photometry.source);
    } else if (change.op == "aim") {
      node.check_keys({"op", "luminaire", "aim"});
      change.luminaire = luminaire(node);
      const Vec3 aim = node.at("aim").direction();
      change.values = {aim.x(), aim.y(), aim.z()};
    } else if (change.op == "lumens") {
      node.check_keys({"op", "luminaire", "lumens"});
      change.luminaire = luminaire(node);
      change.values = {node.at("lumens").number(Range::above(0.0))};
    } else if (change.op == "set_sun") {
      node.check_keys({"op", "altitude_deg", "azimuth_deg", "latitude", "longitude", "utc_offset_h",
                       "datetime", "direct_normal_lux"});
      require_sky(node);
      if (node.json().size() < 2) node.fail("set_sun needs at least one sun key to change");
      change.sun = parse_sun(node, sky_->sun ? &*sky_->sun : nullptr);
      sky_->sun = change.sun;
    } else if (change.op == "set_sky") {
      node.check_keys({"op", "type", "diffuse_horizontal_lux", "ground_reflectance", "sun"});
      require_sky(node);
      if (node.json().size() < 2) node.fail("set_sky needs at least one sky key to change");
      change.sky = parse_sky_update(node, *sky_);
      sky_ = change.sky;
    } else if (change.op == "remove") {
      node.check_keys({"op", "layer"});
      change.layer = layer(node);
      layers_.erase(change.layer);
      std::erase_if(luminaires_, [&](const auto& entry) { return entry.second == change.layer; });
    } else if (change.op == "add") {
      node.check_keys({"op", "geometry"});
      change.layer = add_geometry(node.at("geometry"), change);
    } else if (change.op == "move") {
      node.check_keys({"op", "layer", "translate", "rotate_deg"});
      change.layer = surface_layer(node);
      if (!node.has("translate") && !node.has("rotate_deg"))
        node.fail("move needs \"translate\" and/or \"rotate_deg\"");
      const Vec3 translate = node.has("translate") ? node.at("translate").vec3() : Vec3::Zero();
      const Vec3 rotate = node.has("rotate_deg") ? node.at("rotate_deg").vec3() : Vec3::Zero();
      // [tx, ty, tz, rx, ry, rz]: rotated as a geometry transform (X, Y, Z about the origin), then
      // translated.
      change.values = {translate.x(), translate.y(), translate.z(),
                       rotate.x(),    rotate.y(),    rotate.z()};
    } else {
      op.fail_expected(
          "one of set_reflectance, scale_flux, set_spectrum, set_photometry, aim, "
          "lumens, set_sun, set_sky, remove, add, move");
    }
    return change;
  }

 private:
  std::string layer(const JsonRef& node) const {
    const JsonRef name_node = node.at("layer");
    const std::string name = name_node.nonempty_string();
    if (!layers_.contains(name))
      name_node.fail(fmt::format("no layer '{}' {}", name, known_layers()));
    return name;
  }

  std::string surface_layer(const JsonRef& node) const {
    const std::string name = layer(node);
    if (!layers_.at(name).surfaces)
      node.at("layer").fail(fmt::format("layer '{}' has no surfaces", name));
    return name;
  }

  std::string luminaire(const JsonRef& node) const {
    const JsonRef name_node = node.at("luminaire");
    const std::string name = name_node.nonempty_string();
    if (!luminaires_.contains(name)) {
      std::string known;
      for (const auto& [existing, layer_name] : luminaires_)
        known += (known.empty() ? "" : ", ") + existing;
      name_node.fail(fmt::format("no luminaire '{}' at this point (luminaires: {})", name,
                                 known.empty() ? "none" : known));
    }
    return name;
  }

  std::string known_layers() const {
    std::string known;
    for (const auto& [name, state] : layers_) known += (known.empty() ? "" : ", ") + name;
    return fmt::format("at this point (layers: {})", known.empty() ? "none" : known);
  }

  void require_sky(const JsonRef& node) const {
    if (!sky_) node.at("op").fail("needs a \"sky\" in the scene");
  }

  // Builds the geometry like a "geometry" entry, on copies of the tables: the surfaces appear
  // only when the change is applied. Returns the layer when all surfaces share one.
  std::string add_geometry(const JsonRef& node, ChangeSpec& change) {
    std::vector<Layer> layers = scene_.layers;
    std::vector<Material> materials = scene_.materials;
    std::vector<InputSurface> surfaces;
    GeometryBuilder builder(context_, scene_.band_count(), layers, materials);
    builder.add_entry(node, surfaces);
    std::string single;
    bool one_layer = true;
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      const std::string& name = layers[static_cast<std::size_t>(surfaces[i].layer)].name;
      LayerState& state = layers_[name];
      state.surfaces = true;
      state.emits |= materials[static_cast<std::size_t>(surfaces[i].material)].exitance_lm_m2 > 0.0;
      if (i == 0) single = name;
      one_layer = one_layer && name == single;
    }
    change.added_surfaces = surfaces;
    change.added_layer_table = std::move(layers);
    change.added_material_table = std::move(materials);
    return one_layer ? single : std::string();
  }

  const LoadContext& context_;
  const Scene& scene_;
  std::map<std::string, LayerState> layers_;
  std::map<std::string, std::string> luminaires_;  // name → layer
  std::optional<SkySpec> sky_;
  bool replaying_ = false;  // re-reading changes already applied, for their effects only
};

}  // namespace

std::vector<ChangeSpec> parse_changes(const JsonRef& node, const LoadContext& context,
                                      Scene& scene) {
  ChangeChecker checker(context, scene);
  std::vector<ChangeSpec> changes;
  for (const JsonRef& entry : node.elements()) changes.push_back(checker.parse(entry));
  return changes;
}

}  // namespace imrad::scene_io

namespace imrad {

ChangeSpec parse_change(const std::string& json_text, const std::string& source_name,
                        const Scene& scene, const std::vector<std::string>& earlier,
                        const std::filesystem::path& base_dir) {
  const scene_io::LoadContext context{source_name, base_dir};
  scene_io::ChangeChecker checker(context, scene);
  checker.set_replaying(true);
  for (std::size_t i = 0; i < earlier.size(); ++i) {
    const std::string name = fmt::format("{} (earlier change {})", source_name, i + 1);
    const scene_io::Json entry = scene_io::parse_json_text(earlier[i], name);
    checker.parse(scene_io::JsonRef(entry, name, ""));
  }
  checker.set_replaying(false);
  const scene_io::Json entry = scene_io::parse_json_text(json_text, source_name);
  ChangeSpec change = checker.parse(scene_io::JsonRef(entry, source_name, ""));
  change.json_path = source_name;
  return change;
}

}  // namespace imrad
