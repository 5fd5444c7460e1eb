// Fuzz target: a EULUMDAT file (every symmetry, lamp sets, direct ratios).
#include <sstream>

#include "io/photometry/photometry_loader.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imrad::fuzz::expect_input_error_only([&] {
    std::istringstream in(imrad::fuzz::as_text(data, size));
    imrad::parse_ldt(in, "fuzz.ldt");
  });
  return 0;
}
