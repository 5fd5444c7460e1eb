#include "io/output/output_layout.hpp"

#include <fmt/format.h>

namespace imrad {

std::string OutputLayout::step_name(std::size_t k) {
  return fmt::format("{}/step_{:04d}.vtm", kStepsFolder, k);
}

}  // namespace imrad
