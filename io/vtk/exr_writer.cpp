#include "io/vtk/exr_writer.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <cerrno>
#include <cstddef>
#include <exception>
#include <set>
#include <stdexcept>

#include "io/output/atomic_file.hpp"
#include "io/output/write_failure.hpp"

namespace imrad {
namespace {

void check_channels(int width, int height, const ExrChannels& channels) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("write_exr: image size must be positive, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::set<std::string> names;
  for (const auto& [name, values] : channels) {
    if (name.empty()) throw std::invalid_argument("write_exr: empty channel name");
    if (!names.insert(name).second) {
      throw std::invalid_argument("write_exr: duplicate channel '" + name + "'");
    }
    if (values.size() != pixels) {
      throw std::invalid_argument("write_exr: channel '" + name + "' has " +
                                  std::to_string(values.size()) + " values for " +
                                  std::to_string(pixels) + " pixels");
    }
  }
}

}  // namespace

void write_exr(const std::filesystem::path& path, int width, int height,
               const ExrChannels& channels) {
  check_channels(width, height, channels);
  Imf::Header header(width, height);
  header.compression() = Imf::ZIP_COMPRESSION;
  Imf::FrameBuffer frame;
  for (const auto& [name, values] : channels) {
    header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    frame.insert(name,
                 Imf::Slice::Make(Imf::FLOAT, values.data(), header.dataWindow(), sizeof(float),
                                  sizeof(float) * static_cast<std::size_t>(width)));
  }
  write_atomically(path, [&](const std::filesystem::path& temp) {
    errno = 0;
    try {
      Imf::OutputFile file(temp.c_str(), header);
      file.setFrameBuffer(frame);
      file.writePixels(height);
    } catch (const std::exception&) {
      throw write_failure(temp);  // OpenEXR's message names the temporary; errno says why
    }
  });
}

ExrImage read_exr_channels(const std::filesystem::path& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    ExrImage image;
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    const std::size_t row = static_cast<std::size_t>(image.width);
    const std::size_t pixels = row * static_cast<std::size_t>(image.height);
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
      image.channels.emplace_back(it.name(), std::vector<float>(pixels));
    }
    Imf::FrameBuffer frame;
    for (auto& [name, values] : image.channels) {
      // Make() shifts the base so that the data window's origin lands on values[0].
      frame.insert(name, Imf::Slice::Make(Imf::FLOAT, values.data(), window, sizeof(float),
                                          sizeof(float) * row));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read '" + path.string() + "': " + e.what());
  }
}

}  // namespace imrad
