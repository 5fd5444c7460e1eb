#pragma once
// What every fuzz target shares: bad input may only end in InputError (the one-line error the
// imrad command prints with exit status 2); anything else escapes, and libFuzzer reports it
// as a finding, as it does crashes, sanitizer reports, leaks and hangs.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "io/input_error.hpp"

namespace imrad::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

template <typename Parse>
void expect_input_error_only(Parse&& parse) {
  try {
    parse();
  } catch (const InputError&) {
    // A clear refusal is the right answer to most fuzzed input.
  }
}

// A folder of this process's own under the temporary folder, for targets that read files.
inline std::filesystem::path scratch_folder(const std::string& target) {
  std::string name = "imrad_fuzz_" + target + "_";
  name += std::to_string(static_cast<long>(::getpid()));
  const auto folder = std::filesystem::temp_directory_path() / name;
  std::filesystem::create_directories(folder);
  return folder;
}

inline void write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace imrad::fuzz
