#include "engines/VtkErrors.hpp"
#include <mutex>
#include <sstream>
#include <utility>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

namespace spall {

namespace {
thread_local std::string lastError;

// "ERROR: In /path/vtkXMLWriter.cxx, line 123\nvtkXMLPolyDataWriter (0x5581...): Error opening
// output file ...\n  Debug: Off\n..." -> "Error opening output file ...": the message line without
// the source location, class name, address and the object dump that may follow.
std::string condense(const char* text) {
  std::istringstream in(text ? text : "");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("ERROR: In ", 0) == 0 || line.rfind("Warning: In ", 0) == 0) continue;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto addr = line.find("): ");
    if (addr != std::string::npos && line.find(" (0x") < addr) line = line.substr(addr + 3);
    return line.substr(0, 300);
  }
  return "";
}

class CapturingOutputWindow : public vtkOutputWindow {
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);
  // The first error since the last take: later ones are consequences (the pipeline's failure).
  void DisplayErrorText(const char* text) override {
    if (lastError.empty()) lastError = condense(text);
  }
  // Warnings and plain text would otherwise go to the terminal in VTK's multi-line form; a
  // write or read that fails reports its error, so they are dropped.
  void DisplayText(const char*) override {}
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
};
vtkStandardNewMacro(CapturingOutputWindow);
} // namespace

void captureVtkErrors() {
  static std::once_flag once;
  std::call_once(once, [] {
    vtkNew<CapturingOutputWindow> w;
    vtkOutputWindow::SetInstance(w);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // VTK 9 also logs errors itself
  });
}

std::string takeVtkError() {
  return std::exchange(lastError, std::string());
}

} // namespace spall
