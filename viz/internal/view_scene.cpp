#include "viz/internal/view_scene.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "viz/base/array_units.hpp"
#include "viz/base/colour_map.hpp"

namespace imrad::viz {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kBackground[3] = {1.0, 1.0, 1.0};
constexpr double kNoDataGrey[3] = {0.72, 0.72, 0.72};
// Mesh lines in a hue the colour map never takes (it runs black, purple, crimson, orange, pale
// yellow), so they show over its dark end as over its light one.
constexpr double kLineColour[3] = {0.0, 0.78, 1.0};

std::string format_value(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

void style_text(vtkTextProperty* text, int size, bool bold) {
  text->SetColor(0.05, 0.05, 0.05);
  text->SetFontFamilyToArial();
  text->SetFontSize(size);
  text->SetBold(bold ? 1 : 0);
  text->SetItalic(0);
  text->SetShadow(0);
}

void on_render_start(vtkObject* /*caller*/, unsigned long /*event*/, void* client, void* /*data*/) {
  static_cast<ViewScene*>(client)->update_outlines();
}

}  // namespace

ViewScene::ViewScene(const MultiblockFile& result, const std::vector<vtkDataSet*>& wire_meshes,
                     const SceneSettings& settings)
    : result_(&result),
      settings_(settings),
      bounds_(result.bounds()),
      scene_(vtkSmartPointer<vtkRenderer>::New()),
      legend_(vtkSmartPointer<vtkRenderer>::New()),
      table_(vtkSmartPointer<vtkLookupTable>::New()),
      bar_(vtkSmartPointer<vtkScalarBarActor>::New()),
      lines_(vtkSmartPointer<vtkActor>::New()) {
  scene_->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  legend_->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  legend_->InteractiveOff();

  add_block_actors();

  outlines_ = std::make_unique<FacingOutlines>(wire_meshes);
  auto line_mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  line_mapper->SetInputData(outlines_->output());
  line_mapper->ScalarVisibilityOff();
  lines_->SetMapper(line_mapper);
  lines_->GetProperty()->SetColor(kLineColour[0], kLineColour[1], kLineColour[2]);
  lines_->GetProperty()->LightingOff();
  scene_->AddActor(lines_);

  table_->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i) {
    const auto rgb = perceptual_colour((i + 0.5) / 256.0);
    table_->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  table_->SetNanColor(kNoDataGrey[0], kNoDataGrey[1], kNoDataGrey[2], 1.0);

  bar_->SetLookupTable(table_);
  bar_->SetPosition(0.08, 0.08);
  bar_->SetWidth(0.84);
  bar_->SetHeight(0.84);
  bar_->SetBarRatio(0.28);
  bar_->SetMaximumNumberOfColors(256);
  bar_->SetTextPad(4);
  bar_->UseCustomLabelsOn();
  bar_->SetLabelFormat("%.4g");
  bar_->UnconstrainedFontSizeOn();
  legend_->AddActor2D(bar_);

  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(on_render_start);
  callback->SetClientData(this);
  render_observer_ = scene_->AddObserver(vtkCommand::StartEvent, callback);

  set_pixel_scale(1);
  apply_color();
  set_wireframe(settings_.wireframe);
  set_culling(settings_.culling);
}

void ViewScene::add_block_actors() {
  for (const Block& block : result_->blocks) {
    auto mapper = vtkSmartPointer<vtkDataSetMapper>::New();
    mapper->SetInputData(block.data);
    mapper->SetLookupTable(table_);
    mapper->UseLookupTableScalarRangeOn();
    mapper->SetColorModeToMapScalars();
    mapper->InterpolateScalarsBeforeMappingOn();  // exact colours between vertices, log too
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    // Flat colours: the pixel shows the value, not the value times a shading term.
    actor->GetProperty()->SetAmbient(1.0);
    actor->GetProperty()->SetDiffuse(0.0);
    actor->GetProperty()->SetSpecular(0.0);
    scene_->AddActor(actor);
    mappers_.push_back(mapper);
    surfaces_.push_back(actor);
  }
}

void ViewScene::set_result(const MultiblockFile& result,
                           const std::vector<vtkDataSet*>& wire_meshes) {
  for (const auto& actor : surfaces_) scene_->RemoveActor(actor);
  surfaces_.clear();
  mappers_.clear();
  result_ = &result;  // bounds_ stay: 'r' frames the scene as first shown
  add_block_actors();
  outlines_ = std::make_unique<FacingOutlines>(wire_meshes);
  if (auto* mapper = vtkPolyDataMapper::SafeDownCast(lines_->GetMapper())) {
    mapper->SetInputData(outlines_->output());
  }
  outlines_camera_time_ = 0;
  set_culling(settings_.culling);
  apply_color();
}

ViewScene::~ViewScene() {
  scene_->RemoveObserver(render_observer_);
}

void ViewScene::attach(vtkRenderWindow* window) {
  window->AddRenderer(scene_);
  window->AddRenderer(legend_);
}

double scene_viewport_fraction(int window_width_px, int pixel_scale) {
  const double legend_px = 190.0 * pixel_scale;  // fits "L_cd_m2 [cd/m²]" in the title font
  const double width = std::max(window_width_px, 1);
  return 1.0 - std::clamp(legend_px / width, 0.12, 0.4);
}

void ViewScene::update_layout(int window_width) {
  scene_fraction_ = scene_viewport_fraction(window_width, pixel_scale_);
  scene_->SetViewport(0.0, 0.0, scene_fraction_, 1.0);
  legend_->SetViewport(scene_fraction_, 0.0, 1.0, 1.0);
}

void ViewScene::set_pixel_scale(int scale) {
  pixel_scale_ = scale;
  style_text(bar_->GetTitleTextProperty(), 15 * scale, true);
  style_text(bar_->GetLabelTextProperty(), 13 * scale, false);
  lines_->GetProperty()->SetLineWidth(static_cast<float>(scale));
}

void ViewScene::set_color(const ColorArray& color) {
  settings_.color = color;
  apply_color();
}

void ViewScene::set_log_scale(bool on) {
  settings_.log_scale = on;
  apply_color();
}

void ViewScene::set_wireframe(bool on) {
  settings_.wireframe = on;
  lines_->SetVisibility(on ? 1 : 0);
  outlines_camera_time_ = 0;  // rebuilt at the next render
}

void ViewScene::set_culling(bool on) {
  settings_.culling = on;
  for (const auto& actor : surfaces_) actor->GetProperty()->SetBackfaceCulling(on ? 1 : 0);
  outlines_camera_time_ = 0;  // the set of drawn outlines changes with culling
}

void ViewScene::apply_color() {
  range_ = color_range(result_->stats(settings_.color), settings_.log_scale);
  table_->SetScale(settings_.log_scale ? VTK_SCALE_LOG10 : VTK_SCALE_LINEAR);
  table_->SetRange(range_.lo, range_.hi);
  table_->Build();
  for (std::size_t i = 0; i < mappers_.size(); ++i) {
    vtkDataSetMapper* mapper = mappers_[i];
    if (find_array(result_->blocks[i].data, settings_.color) == nullptr) {
      mapper->ScalarVisibilityOff();  // this block lacks the array: plain grey
      surfaces_[i]->GetProperty()->SetColor(kNoDataGrey[0], kNoDataGrey[1], kNoDataGrey[2]);
      continue;
    }
    mapper->ScalarVisibilityOn();
    if (settings_.color.association == ArrayAssociation::point) {
      mapper->SetScalarModeToUsePointFieldData();
    } else {
      mapper->SetScalarModeToUseCellFieldData();
    }
    mapper->SelectColorArray(settings_.color.name.c_str());
    mapper->Modified();
  }
  const std::vector<double> ticks = nice_ticks(range_, settings_.log_scale);
  vtkNew<vtkDoubleArray> labels;
  for (const double tick : ticks) labels->InsertNextValue(tick);
  bar_->SetCustomLabels(labels);
  bar_->SetTitle(scalar_bar_title(settings_.color.name, settings_.log_scale).c_str());
}

void ViewScene::place_camera(const CameraSpec& spec, int window_width, int window_height) {
  update_layout(window_width * pixel_scale_);
  const double aspect = scene_fraction_ * window_width / std::max(window_height, 1);
  const CameraPose pose = imrad::place_camera(spec, bounds_, aspect);
  vtkCamera* camera = scene_->GetActiveCamera();
  camera->SetPosition(pose.position.data());
  camera->SetFocalPoint(pose.focal_point.data());
  camera->SetViewUp(pose.view_up.data());
  camera->SetViewAngle(pose.view_angle_deg);
  camera->ParallelProjectionOff();
  scene_->ResetCameraClippingRange();
  outlines_camera_time_ = 0;
}

void ViewScene::update_outlines() {
  vtkCamera* camera = scene_->GetActiveCamera();
  const int* size = scene_->GetSize();  // the scene viewport, pixels
  if (!settings_.wireframe ||
      (camera->GetMTime() == outlines_camera_time_ && size[1] == outlines_height_px_)) {
    return;
  }
  outlines_camera_time_ = camera->GetMTime();
  outlines_height_px_ = size[1];
  OutlineView view;
  view.cull_back_faces = settings_.culling;
  view.parallel = camera->GetParallelProjection() != 0;
  const double height_px = std::max(size[1], 1);
  double v[3];
  camera->GetPosition(v);
  view.eye = Vec3(v[0], v[1], v[2]);
  camera->GetDirectionOfProjection(v);
  view.to_camera = -Vec3(v[0], v[1], v[2]);
  view.pixel_size = view.parallel
                        ? 2.0 * camera->GetParallelScale() / height_px
                        : 2.0 * std::tan(0.5 * camera->GetViewAngle() * kPi / 180.0) / height_px;
  outlines_->update(view);
}

std::string ViewScene::describe_color() const {
  return scalar_bar_title(settings_.color.name, false) + ", " +
         (settings_.log_scale ? "log " : "linear ") + format_value(range_.lo) + " .. " +
         format_value(range_.hi) +
         (settings_.color.association == ArrayAssociation::cell ? " (cell data)" : "");
}

}  // namespace imrad::viz
