#pragma once
// Which array colours the surfaces: --array NAME, else E_<layer> for --layer, else E_total.
// Works on the names found in a result file; no VTK.
#include <optional>
#include <string>
#include <vector>

namespace imrad {

enum class ArrayAssociation { point, cell };

struct ColorArray {
  std::string name;
  ArrayAssociation association = ArrayAssociation::point;
  bool operator==(const ColorArray&) const = default;
};

// The array names present in at least one block of a file, in first-seen order.
struct ArrayCatalog {
  std::vector<std::string> point_arrays;
  std::vector<std::string> cell_arrays;
  std::vector<std::string> layer_names;  // field data layer_names; empty when absent

  bool has_point_array(const std::string& name) const;
  bool has_cell_array(const std::string& name) const;
};

// Layers with an E_<layer> point array: layer_names order when known, else taken from the
// array names (E_* other than E_total and the spectral E_total_<nm>nm).
std::vector<std::string> lit_layers(const ArrayCatalog& catalog);

// Point arrays first (the illuminances), then cell arrays: the order 'n'/'p' step through.
std::vector<ColorArray> colorable_arrays(const ArrayCatalog& catalog);

// Throws InputError naming the unknown array or layer, the file, and the available ones.
// With both, --array colours and --layer only picks the interaction mesh to draw.
ColorArray choose_color_array(const ArrayCatalog& catalog, const std::optional<std::string>& array,
                              const std::optional<std::string>& layer, const std::string& file);

// Throws InputError unless layer is one of lit_layers(catalog).
void check_layer(const ArrayCatalog& catalog, const std::string& layer, const std::string& file);

std::string join_names(const std::vector<std::string>& names);

}  // namespace imrad
