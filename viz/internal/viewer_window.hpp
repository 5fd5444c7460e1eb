#pragma once
// Viz-private: the interactive window (trackball camera and the viewer's keys).
#include <string>
#include <vector>

#include "viz/base/array_choice.hpp"
#include "viz/base/camera_preset.hpp"
#include "viz/internal/view_scene.hpp"

namespace imrad::viz {

struct WindowSetup {
  CameraSpec camera;  // where 'r' puts the camera back
  int width = 1600, height = 1000;
  std::vector<ColorArray> arrays;  // what 'n' / 'p' step through
  std::string title;               // window title and the status line's file name
};

class LiveControls;

// Returns when the user presses 'q' or closes the window. With `live` (imrad view --live) its
// keys and slider are added and a repeating timer polls it for new results.
void run_window(ViewScene& scene, const WindowSetup& setup, LiveControls* live = nullptr);

}  // namespace imrad::viz
