#include "viz/internal/viewer_window.hpp"

#include <vtkCallbackCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include <functional>

#include "viz/internal/live_controls.hpp"
#include "viz/internal/viewer_keys.hpp"

namespace imrad::viz {
namespace {

// The trackball style with VTK's own key bindings (w = all wireframe, p = pick, ...) replaced
// by the viewer's: every character goes to on_key.
class ViewerStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static ViewerStyle* New();
  vtkTypeMacro(ViewerStyle, vtkInteractorStyleTrackballCamera)

      std::function<void(char)> on_key;

  void OnChar() override {
    const char key = this->Interactor->GetKeyCode();
    if (key == 'q' || key == 'Q') {
      this->Interactor->ExitCallback();
      return;
    }
    if (on_key) on_key(key);
  }
};
vtkStandardNewMacro(ViewerStyle);

void on_resize(vtkObject* caller, unsigned long /*event*/, void* client, void* /*data*/) {
  // The legend strip keeps its width in pixels when the window is resized.
  auto* window = static_cast<vtkRenderWindow*>(caller);
  static_cast<ViewScene*>(client)->update_layout(window->GetSize()[0]);
}

constexpr unsigned long kLivePollMs = 100;

struct LiveTimer {
  LiveControls* live;
  ViewerKeys* keys;
  vtkRenderWindow* window;
};

void on_timer(vtkObject* /*caller*/, unsigned long /*event*/, void* client, void* /*data*/) {
  auto* timer = static_cast<LiveTimer*>(client);
  if (timer->live->poll()) {
    timer->keys->refresh_status();  // the range follows the new result
    timer->window->Render();
  }
}

}  // namespace

void run_window(ViewScene& scene, const WindowSetup& setup, LiveControls* live) {
  vtkNew<vtkRenderWindow> window;
  window->SetSize(setup.width, setup.height);
  window->SetWindowName(("imrad view: " + setup.title).c_str());
  window->SetMultiSamples(0);  // see screenshot.cpp: multisampling hides mesh lines
  scene.attach(window);
  scene.place_camera(setup.camera, setup.width, setup.height);

  ViewerKeys keys(scene, setup.arrays, setup.title, [&] {
    const int* size = window->GetSize();
    scene.place_camera(setup.camera, size[0], size[1]);
  });
  scene.scene_renderer()->AddActor2D(keys.help());
  scene.scene_renderer()->AddActor2D(keys.status());
  if (live != nullptr) {
    keys.add_help(kLiveKeyHelp);
    scene.scene_renderer()->AddActor2D(live->overlay());
  }

  vtkNew<vtkCallbackCommand> resize;
  resize->SetClientData(&scene);
  resize->SetCallback(on_resize);
  window->AddObserver(vtkCommand::WindowResizeEvent, resize);

  vtkNew<ViewerStyle> style;
  style->on_key = [&](char key) {
    if ((live != nullptr && live->press(key)) || keys.press(key)) window->Render();
  };
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  interactor->SetInteractorStyle(style);
  style->SetDefaultRenderer(scene.scene_renderer());
  interactor->Initialize();
  LiveTimer timer{live, &keys, window};
  vtkNew<vtkCallbackCommand> poll;
  if (live != nullptr) {
    live->attach(interactor, scene.scene_renderer());
    poll->SetClientData(&timer);
    poll->SetCallback(on_timer);
    interactor->AddObserver(vtkCommand::TimerEvent, poll);
    interactor->CreateRepeatingTimer(kLivePollMs);
  }
  window->Render();
  interactor->Start();
  if (live != nullptr) {
    interactor->RemoveObserver(poll);
    live->detach();  // the slider goes before the interactor
  }
}

}  // namespace imrad::viz
