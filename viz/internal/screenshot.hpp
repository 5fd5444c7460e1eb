#pragma once
// Viz-private: renders a ViewScene off screen and writes it as a PNG of the given size.
#include <filesystem>

#include "viz/base/camera_preset.hpp"
#include "viz/internal/view_scene.hpp"

namespace imrad::viz {

// The file is written to a temporary name and renamed, never left half-written.
void write_screenshot(ViewScene& scene, const CameraSpec& camera, int width, int height,
                      const std::filesystem::path& png_path);

// imrad view's --screenshot: writes it and says so on stdout; on failure one line on stderr.
// Returns the exit status (0, or 1 when the file could not be written).
int write_screenshot_and_report(ViewScene& scene, const CameraSpec& camera, int width, int height,
                                const std::filesystem::path& png_path);

}  // namespace imrad::viz
