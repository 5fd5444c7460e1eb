#include "solver/dynamic/change.hpp"

namespace imrad {

const std::vector<std::string_view>& op_names() {
  // In the order of ChangeOp's alternatives.
  static const std::vector<std::string_view> names = {"set_reflectance",
                                                      "scale_flux",
                                                      "set_spectrum",
                                                      "set_photometry",
                                                      "aim",
                                                      "lumens",
                                                      "set_sun",
                                                      "set_sky",
                                                      "remove",
                                                      "add",
                                                      "move"};
  static_assert(std::variant_size_v<ChangeOp> == 11, "one name per op");
  return names;
}

std::string_view op_name(const ChangeOp& op) {
  return op_names()[op.index()];
}

}  // namespace imrad
