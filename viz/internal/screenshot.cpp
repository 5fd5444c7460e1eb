#include "viz/internal/screenshot.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <iostream>
#include <stdexcept>
#include <string>

#include "io/output/atomic_file.hpp"
#include "viz/base/vtk_errors.hpp"

namespace imrad::viz {
namespace {

// Figures are rendered at this many times the size and box-filtered down: anti-aliasing
// without multisampling, whose per-sample depth test eats mesh lines lying on surfaces.
constexpr int kSupersampling = 2;
constexpr int kMaxRenderSize = 8192;  // keeps the off-screen buffer within what GL allows

// RGB image of width·s × height·s → width × height, each pixel the mean of an s × s block.
vtkSmartPointer<vtkImageData> box_downsample(vtkImageData* big, int width, int height, int s) {
  auto* in = vtkUnsignedCharArray::SafeDownCast(big->GetPointData()->GetScalars());
  if (in == nullptr || in->GetNumberOfComponents() != 3) {
    throw std::runtime_error("the rendered image is not 8-bit RGB");
  }
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->SetDimensions(width, height, 1);
  out->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixels = static_cast<unsigned char*>(out->GetScalarPointer());
  const unsigned char* source = in->GetPointer(0);
  const int big_width = width * s;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < s; ++dy) {
          for (int dx = 0; dx < s; ++dx) {
            sum += source[3 * ((y * s + dy) * big_width + (x * s + dx)) + c];
          }
        }
        pixels[3 * (y * width + x) + c] = static_cast<unsigned char>((sum + s * s / 2) / (s * s));
      }
    }
  }
  return out;
}

}  // namespace

void write_screenshot(ViewScene& scene, const CameraSpec& camera, int width, int height,
                      const std::filesystem::path& png_path) {
  const int s =
      (width * kSupersampling <= kMaxRenderSize && height * kSupersampling <= kMaxRenderSize)
          ? kSupersampling
          : 1;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width * s, height * s);
  scene.set_pixel_scale(s);
  scene.attach(window);
  scene.place_camera(camera, width, height);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();  // off screen there is only the back buffer
  grab->Update();
  int dims[3];
  grab->GetOutput()->GetDimensions(dims);
  if (dims[0] != width * s || dims[1] != height * s) {
    throw std::runtime_error("the renderer gave a " + std::to_string(dims[0]) + "x" +
                             std::to_string(dims[1]) + " image, not the size asked for");
  }
  const vtkSmartPointer<vtkImageData> image = box_downsample(grab->GetOutput(), width, height, s);

  write_atomically(png_path, [&](const std::filesystem::path& temp_path) {
    vtkNew<vtkPNGWriter> writer;
    vtkNew<ErrorCollector> errors;
    writer->AddObserver(vtkCommand::ErrorEvent, errors);
    writer->SetFileName(temp_path.string().c_str());
    writer->SetInputData(image);
    writer->Write();
    if (errors->has_error()) throw std::runtime_error(errors->first_error());
  });
}

int write_screenshot_and_report(ViewScene& scene, const CameraSpec& camera, int width, int height,
                                const std::filesystem::path& png_path) {
  try {
    write_screenshot(scene, camera, width, height, png_path);
  } catch (const std::exception& e) {
    std::cerr << "imrad view: cannot write " << png_path.string() << ": " << e.what() << "\n";
    return 1;
  }
  std::cout << "imrad view: wrote " << png_path.string() << " (" << width << "x" << height << ")\n";
  return 0;
}

}  // namespace imrad::viz
