#pragma once
// A luminance picture (or an illuminance one) of a solved result: one ray per pixel centre
// through a pinhole camera, cast with Embree, the array interpolated at the closest hit.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "viz/render/pinhole_camera.hpp"
#include "viz/render/render_surfaces.hpp"

namespace imrad {

// What a pixel's ray met first. Only `surface` pixels hold a value of the array; the others
// are 0 (SPEC.md §1: surfaces are one-sided, and the back of one has no luminance array).
enum class PixelKind : std::uint8_t { surface, back_face, no_array, miss };

struct LuminanceImage {
  int width = 0, height = 0;
  std::vector<float> values;  // row-major, x fastest, row 0 at the top (as EXR stores it)
  std::vector<PixelKind> kinds;

  std::size_t count(PixelKind kind) const;
  float at(int x, int y) const {
    return values[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)];
  }
};

struct RenderSettings {
  // Let rays pass through back faces, as the viewer's culling does, so a preset camera outside
  // a closed room sees into it (the default: surfaces are one-sided, SPEC.md §1). Off: a back
  // face is a black (0) pixel.
  bool cull_back_faces = true;
};

LuminanceImage render_luminance(const RenderSurfaces& surfaces, const PinholeCamera& camera,
                                const RenderSettings& settings);

}  // namespace imrad
