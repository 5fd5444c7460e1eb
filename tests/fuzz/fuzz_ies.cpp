// Fuzz target: an IES LM-63 file (any header year, TILT, type A/B/C photometry).
#include <sstream>

#include "io/photometry/photometry_loader.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imrad::fuzz::expect_input_error_only([&] {
    std::istringstream in(imrad::fuzz::as_text(data, size));
    imrad::parse_ies(in, "fuzz.ies");
  });
  return 0;
}
