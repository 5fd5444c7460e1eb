#pragma once
// Viz-private (VTK types): the window side of `imrad view --live` — keys and a slider that
// ask a LiveSession for changes, and the timer poll that swaps the displayed result when the
// worker has a new one. Apart from the window so it can be driven by tests without one.
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSliderRepresentation2D.h>
#include <vtkSliderWidget.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "solver/results.hpp"
#include "viz/base/live_session.hpp"
#include "viz/internal/multiblock_file.hpp"
#include "viz/internal/view_scene.hpp"

namespace imrad::viz {

// The live keys, appended to the key help.
extern const char* const kLiveKeyHelp;

// MultiBlockResult → the blocks the viewer draws, through io's own VTK conversion (write_vtm
// into `vtm_path`, read back: binary doubles, so the values are the result's bit for bit).
MultiblockFile live_multiblock(const MultiBlockResult& result,
                               const std::filesystem::path& vtm_path);

// The blocks as mesh-line sources (the result's own cells).
std::vector<vtkDataSet*> block_meshes(const MultiblockFile& file);

class LiveControls {
 public:
  // `file` holds what `scene` shows (the session's first result); swaps replace it.
  // `scratch`: a private folder for the conversion.
  LiveControls(LiveSession& session, ViewScene& scene, std::unique_ptr<MultiblockFile>& file,
               std::uint64_t generation, std::filesystem::path scratch);
  ~LiveControls();
  LiveControls(const LiveControls&) = delete;
  LiveControls& operator=(const LiveControls&) = delete;

  // '[' / ']' previous / next control, '+' '=' / '-' one step up / down, '0' back to the
  // scene's value. False when the key is not one of these.
  bool press(char key);
  // Timer: takes a newer result into the scene and refreshes the text. True when something
  // changed on screen.
  bool poll();
  // The slider of the current control, in `renderer` (the 3D view) of that interactor.
  void attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer);
  void detach();

  vtkTextActor* overlay() const { return overlay_; }
  std::string overlay_text() const;
  int current() const { return current_; }
  std::uint64_t generation() const { return generation_; }

 private:
  void request(double value);
  void sync_slider();
  void on_slider_end();
  static void slider_event(vtkObject* caller, unsigned long event, void* client, void* data);

  LiveSession& session_;
  ViewScene& scene_;
  std::unique_ptr<MultiblockFile>& file_;
  std::uint64_t generation_ = 0;
  std::filesystem::path scratch_;
  int swaps_ = 0;
  int current_ = 0;
  std::string shown_progress_;
  vtkSmartPointer<vtkTextActor> overlay_;
  vtkSmartPointer<vtkSliderRepresentation2D> slider_rep_;
  vtkSmartPointer<vtkSliderWidget> slider_;
};

}  // namespace imrad::viz
