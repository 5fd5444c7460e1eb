#pragma once
// Viz-private (VTK types): what the viewer's keys do to a ViewScene and the text overlays,
// apart from the window so it can be tested without one.
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <functional>
#include <string>
#include <vector>

#include "viz/base/array_choice.hpp"
#include "viz/internal/view_scene.hpp"

namespace imrad::viz {

// The key help shown by 'h'.
extern const char* const kKeyHelp;

class ViewerKeys {
 public:
  // arrays: what 'n' / 'p' step through; title: the file name on the status line;
  // reset_camera: what 'r' does (it needs the window's size).
  ViewerKeys(ViewScene& scene, std::vector<ColorArray> arrays, std::string title,
             std::function<void()> reset_camera);

  // Applies one key; false when the key means nothing here ('q' is the window's).
  bool press(char key);

  vtkTextActor* help() const { return help_; }
  vtkTextActor* status() const { return status_; }
  std::string status_text() const;
  // After the scene changed from outside (a live result): the range on the status line.
  void refresh_status() { update_status(); }
  // More lines under the key help (the live controls' keys).
  void add_help(const std::string& lines);

 private:
  void update_status();

  ViewScene& scene_;
  std::vector<ColorArray> arrays_;
  std::size_t current_ = 0;
  std::string title_;
  std::function<void()> reset_camera_;
  vtkSmartPointer<vtkTextActor> help_, status_;
};

}  // namespace imrad::viz
