#include "viz/internal/live_controls.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkProperty2D.h>
#include <vtkTextProperty.h>

#include <cmath>
#include <utility>

#include "io/vtk/vtk_writer.hpp"

namespace imrad::viz {

const char* const kLiveKeyHelp =
    "live changes (the slider sets the current control):\n"
    "[  ]  previous / next control\n"
    "+  -  current control one step up / down   0  back to the scene's value";

namespace {

void style_text(vtkTextProperty* text, int size) {
  text->SetFontFamilyToArial();
  text->SetFontSize(size);
  text->SetColor(0.05, 0.05, 0.05);
  text->SetBold(0);
  text->SetItalic(0);
  text->SetShadow(0);
}

}  // namespace

MultiblockFile live_multiblock(const MultiBlockResult& result,
                               const std::filesystem::path& vtm_path) {
  write_vtm(result, vtm_path);
  return read_multiblock(vtm_path);
}

std::vector<vtkDataSet*> block_meshes(const MultiblockFile& file) {
  std::vector<vtkDataSet*> meshes;
  for (const Block& block : file.blocks) meshes.push_back(block.data);
  return meshes;
}

LiveControls::LiveControls(LiveSession& session, ViewScene& scene,
                           std::unique_ptr<MultiblockFile>& file, std::uint64_t generation,
                           std::filesystem::path scratch)
    : session_(session),
      scene_(scene),
      file_(file),
      generation_(generation),
      scratch_(std::move(scratch)),
      overlay_(vtkSmartPointer<vtkTextActor>::New()) {
  style_text(overlay_->GetTextProperty(), 15);
  overlay_->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
  overlay_->GetTextProperty()->SetBackgroundOpacity(0.8);
  overlay_->GetTextProperty()->SetJustificationToRight();
  overlay_->GetTextProperty()->SetVerticalJustificationToTop();
  overlay_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  overlay_->SetPosition(0.99, 0.98);
  overlay_->SetInput(overlay_text().c_str());
}

LiveControls::~LiveControls() {
  detach();
}

void LiveControls::detach() {
  if (!slider_) return;
  slider_->EnabledOff();
  slider_->SetInteractor(nullptr);
  slider_ = nullptr;
}

std::string LiveControls::overlay_text() const {
  const std::vector<LiveControl>& controls = session_.controls();
  if (controls.empty()) return "live: this scene has nothing to change";
  const LiveControl& c = controls[static_cast<std::size_t>(current_)];
  std::string text = "live [" + std::to_string(current_ + 1) + "/" +
                     std::to_string(controls.size()) + "]  " +
                     (c.kind == LiveControlKind::visible ? "layer " + c.label : c.label) + ": " +
                     live_value_text(c, session_.value(current_)) + "   ([ ] choose, + - change)";
  const std::string progress = session_.progress_text();
  if (!progress.empty()) text += "\n" + progress;
  if (session_.busy()) text += "\n(showing the previous result)";
  return text;
}

bool LiveControls::press(char key) {
  const int count = static_cast<int>(session_.controls().size());
  if (count == 0) return key == '[' || key == ']' || key == '+' || key == '-' || key == '=';
  const LiveControl& c = session_.controls()[static_cast<std::size_t>(current_)];
  switch (key) {
    case '[':
      current_ = (current_ + count - 1) % count;
      break;
    case ']':
      current_ = (current_ + 1) % count;
      break;
    case '+':
    case '=':
      request(c.kind == LiveControlKind::visible ? 1.0 : session_.value(current_) + c.step);
      break;
    case '-':
    case '_':
      request(c.kind == LiveControlKind::visible ? 0.0 : session_.value(current_) - c.step);
      break;
    case '0':
      request(c.initial);
      break;
    default:
      return false;
  }
  sync_slider();
  overlay_->SetInput(overlay_text().c_str());
  return true;
}

void LiveControls::request(double value) {
  if (session_.controls().empty()) return;
  // Steps land on round values (0.35, not 0.3500000004) whatever the start.
  const LiveControl& c = session_.controls()[static_cast<std::size_t>(current_)];
  if (c.step > 0.0 && c.kind != LiveControlKind::visible) {
    const double steps = std::round(value / c.step * 1e6) / 1e6;
    if (std::abs(steps - std::round(steps)) < 1e-6) value = std::round(steps) * c.step;
  }
  session_.request(current_, value);
}

bool LiveControls::poll() {
  bool changed = false;
  if (std::optional<MultiBlockResult> result = session_.take_result(generation_)) {
    auto next = std::make_unique<MultiblockFile>(live_multiblock(*result, scratch_ / "live.vtm"));
    scene_.set_result(*next, block_meshes(*next));
    file_ = std::move(next);  // the old blocks go only now that the scene has let go of them
    ++swaps_;
    changed = true;
  }
  const std::string text = overlay_text();
  if (text != shown_progress_) {
    shown_progress_ = text;
    overlay_->SetInput(text.c_str());
    changed = true;
  }
  return changed;
}

void LiveControls::sync_slider() {
  if (!slider_rep_ || session_.controls().empty()) return;
  const LiveControl& c = session_.controls()[static_cast<std::size_t>(current_)];
  slider_rep_->SetMinimumValue(c.min);
  slider_rep_->SetMaximumValue(c.max);
  slider_rep_->SetValue(session_.value(current_));
  slider_rep_->SetTitleText(c.kind == LiveControlKind::visible ? ("shown: " + c.label).c_str()
                                                               : c.label.c_str());
  slider_rep_->SetLabelFormat(
      c.kind == LiveControlKind::sun_altitude || c.kind == LiveControlKind::sun_azimuth ? "%.0f"
                                                                                        : "%.2f");
}

void LiveControls::on_slider_end() {
  request(slider_rep_->GetValue());
  sync_slider();  // visibility snaps to 0 / 1
  overlay_->SetInput(overlay_text().c_str());
}

void LiveControls::slider_event(vtkObject* /*caller*/, unsigned long event, void* client,
                                void* /*data*/) {
  auto* self = static_cast<LiveControls*>(client);
  if (event == vtkCommand::EndInteractionEvent) self->on_slider_end();
}

void LiveControls::attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer) {
  if (session_.controls().empty()) return;
  slider_rep_ = vtkSmartPointer<vtkSliderRepresentation2D>::New();
  slider_rep_->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedViewport();
  slider_rep_->GetPoint1Coordinate()->SetValue(0.25, 0.1);
  slider_rep_->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  slider_rep_->GetPoint2Coordinate()->SetValue(0.75, 0.1);
  slider_rep_->SetSliderLength(0.02);
  slider_rep_->SetSliderWidth(0.03);
  slider_rep_->SetTubeWidth(0.008);
  slider_rep_->SetEndCapLength(0.01);
  slider_rep_->SetTitleHeight(0.025);
  slider_rep_->SetLabelHeight(0.022);
  slider_rep_->GetTubeProperty()->SetColor(0.55, 0.55, 0.6);
  slider_rep_->GetSliderProperty()->SetColor(0.1, 0.3, 0.8);
  slider_rep_->GetCapProperty()->SetColor(0.3, 0.3, 0.35);
  slider_rep_->GetSelectedProperty()->SetColor(0.9, 0.3, 0.1);
  slider_rep_->GetTitleProperty()->SetColor(0.05, 0.05, 0.05);
  slider_rep_->GetTitleProperty()->SetShadow(0);
  slider_rep_->GetLabelProperty()->SetColor(0.05, 0.05, 0.05);
  slider_rep_->GetLabelProperty()->SetShadow(0);
  sync_slider();

  slider_ = vtkSmartPointer<vtkSliderWidget>::New();
  slider_->SetInteractor(interactor);
  slider_->SetCurrentRenderer(renderer);
  slider_->SetRepresentation(slider_rep_);
  slider_->SetAnimationModeToJump();
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(slider_event);
  callback->SetClientData(this);
  slider_->AddObserver(vtkCommand::EndInteractionEvent, callback);
  slider_->EnabledOn();
}

}  // namespace imrad::viz
