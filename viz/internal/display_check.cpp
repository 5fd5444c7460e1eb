#include "viz/internal/display_check.hpp"

#include <dlfcn.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>

#include <cstdlib>

namespace imrad::viz {
namespace {

// Opens a connection to the X server named by DISPLAY, through libX11 loaded at run time (VTK
// links it; we do not, so no X headers or link flags are needed here). The connection is
// kept for the life of the process: an X server resets when its last client leaves, and
// VTK's own connection a moment later could land in that reset and fail ("bad X server
// connection"; seen in 7 of 16 runs of `imrad view SCENE.json` under a fresh xvfb-run).
bool x_server_answers() {
  static void* const display = [] {
    void* x11 = dlopen("libX11.so.6", RTLD_LAZY | RTLD_LOCAL);
    if (x11 == nullptr) return static_cast<void*>(nullptr);
    using OpenDisplay = void* (*)(const char*);
    auto open_display = reinterpret_cast<OpenDisplay>(dlsym(x11, "XOpenDisplay"));
    return open_display != nullptr ? open_display(nullptr) : nullptr;
  }();
  return display != nullptr;
}

}  // namespace

std::optional<std::string> rendering_unavailable() {
  vtkNew<vtkRenderWindow> window;  // the factory's class; no context is made yet
  if (!window->IsA("vtkXOpenGLRenderWindow")) return std::nullopt;  // EGL/OSMesa need no X
  if (x_server_answers()) return std::nullopt;
  const char* display = std::getenv("DISPLAY");
  const std::string why = (display == nullptr || *display == '\0')
                              ? "DISPLAY is not set"
                              : std::string("no X server answers at DISPLAY=") + display;
  return "imrad view: cannot render: " + why +
         " and this VTK needs X even off screen; run it under a virtual X server: "
         "xvfb-run -a imrad view ...";
}

}  // namespace imrad::viz
