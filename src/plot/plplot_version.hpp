#pragma once
// The PLplot library this process runs with, for `toptrace --version`.
#include <string>

namespace toptrace::plot {

// "PLplot 5.15.0": the loaded library's own version (plgver), not the headers'. plgver copies a
// constant of the library and touches no stream, so it needs no PlplotSession.
std::string plplot_version();

}  // namespace toptrace::plot
