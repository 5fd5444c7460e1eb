#include "viz/bench_plot.hpp"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <array>
#include <stdexcept>

#include "io/output/interrupt_cleanup.hpp"
#include "io/output/temp_name.hpp"
#include "viz/base/vtk_errors.hpp"
#include "viz/internal/display_check.hpp"

namespace imrad {
namespace {

// Distinct colours per curve (RGB), then repeated.
constexpr std::array<std::array<unsigned char, 3>, 4> kColours = {
    {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189}}};

void style_axis(vtkAxis* axis, const std::string& title) {
  axis->SetTitle(title);
  axis->SetLogScale(true);
  axis->GetTitleProperties()->SetFontSize(18);
  axis->GetLabelProperties()->SetFontSize(14);
  axis->SetGridVisible(true);
}

}  // namespace

std::optional<std::string> plot_unavailable() {
  if (!viz::rendering_unavailable()) return std::nullopt;
  return std::string(
      "cannot draw the plot: this VTK needs an X server even off screen; run "
      "under a virtual one: xvfb-run -a imrad bench ...");
}

void write_log_log_plot(const PlotSpec& spec, const std::filesystem::path& png_path) {
  const viz::CapturedVtkOutput captured;
  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(spec.width, spec.height);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(spec.title);
  chart->GetTitleProperties()->SetFontSize(20);
  chart->SetShowLegend(true);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(16);
  style_axis(chart->GetAxis(vtkAxis::BOTTOM), spec.x_title);
  style_axis(chart->GetAxis(vtkAxis::LEFT), spec.y_title);

  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (std::size_t c = 0; c < spec.curves.size(); ++c) {
    const PlotCurve& curve = spec.curves[c];
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> x, y;
    x->SetName(spec.x_title.c_str());
    y->SetName(curve.name.c_str());
    for (std::size_t i = 0; i < curve.x.size(); ++i) {
      if (!(curve.x[i] > 0.0) || !(curve.y[i] > 0.0)) continue;  // log axes: positive only
      x->InsertNextValue(curve.x[i]);
      y->InsertNextValue(curve.y[i]);
    }
    table->AddColumn(x);
    table->AddColumn(y);
    tables.push_back(table);
    const auto& rgb = kColours[c % kColours.size()];
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    line->SetColor(rgb[0], rgb[1], rgb[2], 255);
    line->SetWidth(3.0);
    if (auto* points = vtkPlotPoints::SafeDownCast(line))
      points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
  }
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  create_parent_directories(png_path);
  const std::filesystem::path temp = temporary_sibling(png_path, "png");
  const TemporaryInFlight in_flight(temp);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(temp.string().c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(temp)) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw std::runtime_error(
        "cannot write " + png_path.string() +
        (captured.first_message().empty() ? "" : ": " + captured.first_message()));
  }
  std::filesystem::rename(temp, png_path);
}

}  // namespace imrad
