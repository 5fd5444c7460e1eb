#include "viz/base/vtk_errors.hpp"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>

namespace imrad::viz {
namespace {

class CaptureWindow : public vtkOutputWindow {
 public:
  static CaptureWindow* New();
  vtkTypeMacro(CaptureWindow, vtkOutputWindow)

      void DisplayText(const char* /*text*/) override {}  // plain text and debug output: dropped
  void DisplayErrorText(const char* text) override { keep(text); }
  void DisplayWarningText(const char* text) override { keep(text); }
  void DisplayGenericWarningText(const char* text) override { keep(text); }
  void DisplayDebugText(const char* /*text*/) override {}

  std::string first;

 private:
  void keep(const char* text) {
    if (first.empty() && text != nullptr) first = vtk_message_line(text);
  }
};
vtkStandardNewMacro(CaptureWindow);

}  // namespace

std::string vtk_message_line(const std::string& message) {
  std::string text = message;
  if (const std::size_t newline = text.find('\n');
      text.starts_with("ERROR: In ") || text.starts_with("Warning: In ")) {
    text = newline == std::string::npos ? "" : text.substr(newline + 1);
  }
  if (const std::size_t colon = text.find("): ");
      text.starts_with("vtk") && colon != std::string::npos) {
    text = text.substr(colon + 3);
  }
  if (const std::size_t newline = text.find('\n'); newline != std::string::npos) {
    text = text.substr(0, newline);
  }
  while (!text.empty() && (text.back() == ' ' || text.back() == '\r')) text.pop_back();
  return text.empty() ? "unknown error" : text;
}

void ErrorCollector::Execute(vtkObject* /*caller*/, unsigned long event, void* call_data) {
  if (event != vtkCommand::ErrorEvent || !first_error_.empty()) return;
  first_error_ = vtk_message_line(call_data != nullptr ? static_cast<const char*>(call_data) : "");
}

CapturedVtkOutput::CapturedVtkOutput()
    : previous_(vtkOutputWindow::GetInstance()),
      capture_(CaptureWindow::New()),
      previous_stderr_verbosity_(static_cast<int>(vtkLogger::GetCurrentVerbosityCutoff())) {
  previous_->Register(nullptr);  // SetInstance releases the old instance
  vtkOutputWindow::SetInstance(capture_);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

CapturedVtkOutput::~CapturedVtkOutput() {
  vtkLogger::SetStderrVerbosity(vtkLogger::ConvertToVerbosity(previous_stderr_verbosity_));
  vtkOutputWindow::SetInstance(previous_);
  previous_->UnRegister(nullptr);
  capture_->Delete();
}

const std::string& CapturedVtkOutput::first_message() const {
  return static_cast<CaptureWindow*>(capture_)->first;
}

}  // namespace imrad::viz
