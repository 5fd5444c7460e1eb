#pragma once
// Viz-private (VTK types): collects the error messages a VTK reader raises, so bad files give
// one InputError line rather than a page of vtkErrorMacro output.
#include <vtkCommand.h>
#include <vtkOutputWindow.h>

#include <string>

namespace imrad::viz {

class ErrorCollector : public vtkCommand {
 public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject* caller, unsigned long event, void* call_data) override;

  bool has_error() const { return !first_error_.empty(); }
  // The first message, cut to its first line and without VTK's "ERROR: In file, line" prefix.
  const std::string& first_error() const { return first_error_; }

 private:
  std::string first_error_;
};

// While it lives, VTK's error and warning text (vtkErrorMacro of objects without an observer,
// pipeline executives reporting a failed read) is kept here instead of printed, so a bad file
// gives one InputError line and not a page of log.
class CapturedVtkOutput {
 public:
  CapturedVtkOutput();
  ~CapturedVtkOutput();
  CapturedVtkOutput(const CapturedVtkOutput&) = delete;
  CapturedVtkOutput& operator=(const CapturedVtkOutput&) = delete;

  // The first error or warning, reduced like ErrorCollector's; empty when none.
  const std::string& first_message() const;

 private:
  vtkOutputWindow* previous_;
  vtkOutputWindow* capture_;
  int previous_stderr_verbosity_;  // VTK also logs errors straight to stderr (vtkLogger)
};

// Reduces "ERROR: In file, line N\nvtkClass (0x..): message\n" to "message" (first line).
std::string vtk_message_line(const std::string& text);

}  // namespace imrad::viz
