#pragma once
// VTK prints its errors and warnings itself: several lines, colour-coded, with source file and
// object address. captureVtkErrors() routes them into a per-thread holder instead, so that the
// caller turns a failure into spall's one-line error with VTK's reason condensed into it.
#include <string>

namespace spall {

// Installs the capturing output window (once per process; later calls do nothing).
void captureVtkErrors();
// The last VTK error of this thread, condensed to one line; cleared by the call.
std::string takeVtkError();

} // namespace spall
