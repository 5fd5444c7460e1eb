#include "viz/internal/viewer_keys.hpp"

#include <vtkTextProperty.h>

#include <utility>

namespace imrad::viz {

const char* const kKeyHelp =
    "w  mesh lines on/off\n"
    "l  log / linear scale\n"
    "n  next array   p  previous array\n"
    "b  backface culling on/off\n"
    "r  reset camera\n"
    "h  this help\n"
    "q  quit\n"
    "mouse: left rotate, middle pan, right / wheel zoom";

namespace {

void style_overlay(vtkTextActor* actor, int size) {
  vtkTextProperty* text = actor->GetTextProperty();
  text->SetFontFamilyToArial();
  text->SetFontSize(size);
  text->SetColor(0.05, 0.05, 0.05);
  text->SetBackgroundColor(1.0, 1.0, 1.0);
  text->SetBackgroundOpacity(0.8);
  text->SetFrame(0);
}

}  // namespace

ViewerKeys::ViewerKeys(ViewScene& scene, std::vector<ColorArray> arrays, std::string title,
                       std::function<void()> reset_camera)
    : scene_(scene),
      arrays_(std::move(arrays)),
      title_(std::move(title)),
      reset_camera_(std::move(reset_camera)),
      help_(vtkSmartPointer<vtkTextActor>::New()),
      status_(vtkSmartPointer<vtkTextActor>::New()) {
  for (std::size_t i = 0; i < arrays_.size(); ++i) {
    if (arrays_[i] == scene_.settings().color) current_ = i;
  }
  help_->SetInput(kKeyHelp);
  style_overlay(help_, 16);
  help_->GetTextProperty()->SetVerticalJustificationToTop();
  help_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  help_->SetPosition(0.01, 0.98);
  help_->SetVisibility(0);
  style_overlay(status_, 14);
  status_->SetPosition(8, 8);
  update_status();
}

bool ViewerKeys::press(char key) {
  const std::size_t count = arrays_.size();
  switch (key) {
    case 'w':
      scene_.set_wireframe(!scene_.settings().wireframe);
      break;
    case 'l':
      scene_.set_log_scale(!scene_.settings().log_scale);
      break;
    case 'n':
    case 'p':
      if (count == 0) return false;
      current_ = key == 'n' ? (current_ + 1) % count : (current_ + count - 1) % count;
      scene_.set_color(arrays_[current_]);
      break;
    case 'b':
      scene_.set_culling(!scene_.settings().culling);
      break;
    case 'r':
      if (reset_camera_) reset_camera_();
      break;
    case 'h':
      help_->SetVisibility(help_->GetVisibility() != 0 ? 0 : 1);
      break;
    default:
      return false;
  }
  update_status();
  return true;
}

void ViewerKeys::add_help(const std::string& lines) {
  help_->SetInput((std::string(kKeyHelp) + "\n" + lines).c_str());
}

std::string ViewerKeys::status_text() const {
  const SceneSettings& s = scene_.settings();
  return title_ + "   " + scene_.describe_color() + "   lines " + (s.wireframe ? "on" : "off") +
         ", culling " + (s.culling ? "on" : "off") + "   (h: keys)";
}

void ViewerKeys::update_status() {
  status_->SetInput(status_text().c_str());
}

}  // namespace imrad::viz
