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

  Change parse(const JsonRef& node) {
    node.expect_object();
    Change change;
    change.json_path = node.pointer();
    change.raw_json = node.json().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    const JsonRef op = node.at("op");
    const std::string name = op.is_string() ? op.string() : std::string();
    if (name == "set_reflectance") {
      node.check_keys({"op", "layer", "value"});
      change.op = SetReflectance{surface_layer(node),
                                 parse_reflectance(node.at("value"), scene_.band_count())};
    } else if (name == "scale_flux") {
      node.check_keys({"op", "layer", "factor"});
      ScaleFlux scale{layer(node), "", 1.0};
      if (!layers_.at(scale.layer).emits)
        node.at("layer").fail(
            fmt::format("layer '{}' emits no light (no luminaire, luminous "
                        "surface, sky or sun)",
                        scale.layer));
      scale.factor = node.at("factor").number(Range::at_least(0.0));
      change.op = std::move(scale);
    } else if (name == "set_spectrum") {
      node.check_keys({"op", "luminaire", "spectrum"});
      SetSpectrum set{luminaire(node), "", {}};
      SourceSpectrum spectrum = parse_source_spectrum(node.at("spectrum"), scene_.spectrum);
      set.spectrum_name = std::move(spectrum.name);
      set.band_factors = std::move(spectrum.values);
      change.op = std::move(set);
    } else if (name == "set_photometry") {
      node.check_keys({"op", "luminaire", "photometry"});
      SetPhotometry set{luminaire(node), "", std::nullopt};
      if (!replaying_) {  // a replayed change has no effect on later names; its file may be gone
        PhotometryChoice photometry = parse_photometry(node.at("photometry"), context_);
        set.photometry = std::move(photometry.data);
        set.source = std::move(photometry.source);
      }
      change.op = std::move(set);
    } else if (name == "aim") {
      node.check_keys({"op", "luminaire", "aim"});
      change.op = Aim{luminaire(node), node.at("aim").direction()};
    } else if (name == "lumens") {
      node.check_keys({"op", "luminaire", "lumens"});
      change.op = SetLumens{luminaire(node), node.at("lumens").number(Range::above(0.0))};
    } else if (name == "set_sun") {
      node.check_keys({"op", "altitude_deg", "azimuth_deg", "latitude", "longitude", "utc_offset_h",
                       "datetime", "direct_normal_lux"});
      require_sky(node);
      if (node.json().size() < 2) node.fail("set_sun needs at least one sun key to change");
      SetSun set{parse_sun(node, sky_->sun ? &*sky_->sun : nullptr)};
      sky_->sun = set.sun;
      change.op = std::move(set);
    } else if (name == "set_sky") {
      node.check_keys({"op", "type", "diffuse_horizontal_lux", "ground_reflectance", "sun"});
      require_sky(node);
      if (node.json().size() < 2) node.fail("set_sky needs at least one sky key to change");
      SetSky set{parse_sky_update(node, *sky_)};
      sky_ = set.sky;
      change.op = std::move(set);
    } else if (name == "remove") {
      node.check_keys({"op", "layer"});
      RemoveLayer remove{layer(node)};
      layers_.erase(remove.layer);
      std::erase_if(luminaires_, [&](const auto& entry) { return entry.second == remove.layer; });
      change.op = std::move(remove);
    } else if (name == "add") {
      node.check_keys({"op", "geometry"});
      change.op = add_geometry(node.at("geometry"));
    } else if (name == "move") {
      node.check_keys({"op", "layer", "translate", "rotate_deg"});
      MoveLayer move{surface_layer(node), Vec3::Zero(), Vec3::Zero()};
      if (!node.has("translate") && !node.has("rotate_deg"))
        node.fail("move needs \"translate\" and/or \"rotate_deg\"");
      if (node.has("translate")) move.translate_m = node.at("translate").vec3();
      if (node.has("rotate_deg")) move.rotate_deg = node.at("rotate_deg").vec3();
      change.op = std::move(move);
    } else {
      std::string names;
      for (std::string_view n : op_names()) names += (names.empty() ? "" : ", ") + std::string(n);
      op.fail_expected("one of " + names);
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
  // only when the change is applied. The change's layer is set when all surfaces share one.
  AddSurfaces add_geometry(const JsonRef& node) {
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
    return AddSurfaces{one_layer ? single : std::string(), std::move(surfaces), std::move(layers),
                       std::move(materials)};
  }

  const LoadContext& context_;
  const Scene& scene_;
  std::map<std::string, LayerState> layers_;
  std::map<std::string, std::string> luminaires_;  // name → layer
  std::optional<SkySpec> sky_;
  bool replaying_ = false;  // re-reading changes already applied, for their effects only
};

}  // namespace

std::vector<Change> parse_changes(const JsonRef& node, const LoadContext& context,
                                  const Scene& scene) {
  ChangeChecker checker(context, scene);
  std::vector<Change> changes;
  for (const JsonRef& entry : node.elements()) changes.push_back(checker.parse(entry));
  return changes;
}

}  // namespace imrad::scene_io

namespace imrad {

Change parse_change(const std::string& json_text, const std::string& source_name,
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
  Change change = checker.parse(scene_io::JsonRef(entry, source_name, ""));
  change.json_path = source_name;
  return change;
}

}  // namespace imrad
