#pragma once
// Calculation grids as OpenEXR images (SPEC.md §4 GRID.exr): one 32-bit float channel per
// quantity, lossless ZIP compression, written atomically.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace imrad {

using ExrChannels = std::vector<std::pair<std::string, std::vector<float>>>;

// Each channel holds width*height values, row-major with x (width) fastest; row 0 is the top
// row of the image. Throws std::invalid_argument on a size mismatch, an empty or duplicate
// channel name or a non-positive size; std::runtime_error when the file cannot be written.
void write_exr(const std::filesystem::path& path, int width, int height,
               const ExrChannels& channels);

struct ExrImage {
  int width = 0;
  int height = 0;
  ExrChannels channels;  // in the file's order, which OpenEXR sorts by name
};

// Reads every channel as float (used by tests and tools).
ExrImage read_exr_channels(const std::filesystem::path& path);

}  // namespace imrad
