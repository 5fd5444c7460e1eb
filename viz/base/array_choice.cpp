#include "viz/base/array_choice.hpp"

#include <algorithm>

#include "io/input_error.hpp"

namespace imrad {
namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// E_total_<nm>nm: the per-band totals written for spectral scenes (SPEC.md §4).
bool is_spectral_total(const std::string& name) {
  const std::string prefix = "E_total_", suffix = "nm";
  return name.size() > prefix.size() + suffix.size() && name.starts_with(prefix) &&
         name.ends_with(suffix);
}

}  // namespace

bool ArrayCatalog::has_point_array(const std::string& name) const {
  return contains(point_arrays, name);
}

bool ArrayCatalog::has_cell_array(const std::string& name) const {
  return contains(cell_arrays, name);
}

std::string join_names(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::vector<std::string> lit_layers(const ArrayCatalog& catalog) {
  std::vector<std::string> layers;
  if (!catalog.layer_names.empty()) {
    for (const std::string& layer : catalog.layer_names) {
      if (catalog.has_point_array("E_" + layer)) layers.push_back(layer);
    }
    return layers;
  }
  for (const std::string& name : catalog.point_arrays) {
    if (name.starts_with("E_") && name != "E_total" && !is_spectral_total(name)) {
      layers.push_back(name.substr(2));
    }
  }
  return layers;
}

std::vector<ColorArray> colorable_arrays(const ArrayCatalog& catalog) {
  std::vector<ColorArray> arrays;
  for (const std::string& name : catalog.point_arrays) {
    arrays.push_back({name, ArrayAssociation::point});
  }
  for (const std::string& name : catalog.cell_arrays) {
    arrays.push_back({name, ArrayAssociation::cell});
  }
  return arrays;
}

void check_layer(const ArrayCatalog& catalog, const std::string& layer, const std::string& file) {
  const std::vector<std::string> lit = lit_layers(catalog);
  if (contains(lit, layer)) return;
  const bool known = contains(catalog.layer_names, layer);
  throw InputError("--layer " + layer + ": " + file +
                   (known ? " has no light from that layer" : " has no such layer") +
                   " (layers with an E_<layer> array: " + join_names(lit) + ")");
}

ColorArray choose_color_array(const ArrayCatalog& catalog, const std::optional<std::string>& array,
                              const std::optional<std::string>& layer, const std::string& file) {
  if (layer) check_layer(catalog, *layer, file);
  const std::string name = array ? *array : layer ? "E_" + *layer : "E_total";
  // Point data wins when a name is both (the solution is per vertex).
  if (catalog.has_point_array(name)) return {name, ArrayAssociation::point};
  if (catalog.has_cell_array(name)) return {name, ArrayAssociation::cell};
  std::vector<std::string> all = catalog.point_arrays;
  all.insert(all.end(), catalog.cell_arrays.begin(), catalog.cell_arrays.end());
  throw InputError("--array " + name + ": no such array in " + file +
                   " (available: " + join_names(all) + ")");
}

}  // namespace imrad
