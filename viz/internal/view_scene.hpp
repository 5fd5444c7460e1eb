#pragma once
// Viz-private (VTK types): what the viewer draws, shared by the window and the screenshot:
// one culled, flat-coloured actor per result block, the mesh lines, and the scalar bar in a
// legend strip on the right.
#include <vtkActor.h>
#include <vtkDataSetMapper.h>
#include <vtkLookupTable.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <string>
#include <vector>

#include "viz/base/array_choice.hpp"
#include "viz/base/camera_preset.hpp"
#include "viz/base/color_range.hpp"
#include "viz/internal/facing_outlines.hpp"
#include "viz/internal/multiblock_file.hpp"

namespace imrad::viz {

struct SceneSettings {
  ColorArray color;
  bool log_scale = false;
  bool wireframe = false;
  bool culling = true;  // surfaces are one-sided (SPEC.md §1): hide their backs
};

class ViewScene {
 public:
  // result: the surfaces to colour (kept alive by the caller); wire_meshes: what the mesh
  // lines outline (an interaction mesh block, or the result's own blocks).
  ViewScene(const MultiblockFile& result, const std::vector<vtkDataSet*>& wire_meshes,
            const SceneSettings& settings);
  ~ViewScene();
  ViewScene(const ViewScene&) = delete;
  ViewScene& operator=(const ViewScene&) = delete;

  // Shows another result in place of the current one (imrad view --live): same camera,
  // colour choice, switches and bounds; the range follows the new values. `result` must
  // outlive the scene or the next call.
  void set_result(const MultiblockFile& result, const std::vector<vtkDataSet*>& wire_meshes);

  void attach(vtkRenderWindow* window);
  // Scales text and line widths for a window rendered at `scale` times the final size.
  void set_pixel_scale(int scale);
  vtkRenderer* scene_renderer() const { return scene_; }

  void set_color(const ColorArray& color);
  void set_log_scale(bool on);
  void set_wireframe(bool on);
  void set_culling(bool on);
  const SceneSettings& settings() const { return settings_; }
  ColorRange range() const { return range_; }

  // Splits the window between the 3D view and the legend strip for its width in pixels.
  void update_layout(int window_width);
  // Puts the camera where spec says for a window of that size (the legend strip excluded).
  void place_camera(const CameraSpec& spec, int window_width, int window_height);
  // Keeps the mesh lines on the polygons that face the current camera; called before renders.
  void update_outlines();

  // "E_total [lux], linear 0 .. 175.5", for the terminal and the status line.
  std::string describe_color() const;

 private:
  void apply_color();
  void add_block_actors();

  const MultiblockFile* result_;
  SceneSettings settings_;
  ColorRange range_;
  Bounds3 bounds_;
  vtkSmartPointer<vtkRenderer> scene_, legend_;
  vtkSmartPointer<vtkLookupTable> table_;
  vtkSmartPointer<vtkScalarBarActor> bar_;
  std::vector<vtkSmartPointer<vtkDataSetMapper>> mappers_;
  std::vector<vtkSmartPointer<vtkActor>> surfaces_;
  std::unique_ptr<FacingOutlines> outlines_;
  vtkSmartPointer<vtkActor> lines_;
  vtkMTimeType outlines_camera_time_ = 0;  // the camera the outlines were built for
  int outlines_height_px_ = 0;
  int pixel_scale_ = 1;
  double scene_fraction_ = 0.86;
  unsigned long render_observer_ = 0;
};

// The fraction of a window's width left to the 3D view; the rest, at least a readable width
// of legend, holds the scalar bar.
double scene_viewport_fraction(int window_width_px, int pixel_scale);

}  // namespace imrad::viz
