#pragma once
// The libraries the drawing module runs with, as `toptrace --version` prints them
// (version_text.hpp): the loaded libraries' own versions, asked at run time, not the headers
// toptrace was built with.
#include <string>

namespace toptrace::app {

// One line each, e.g.
//   Mesa 22.3.6 (osmesa: llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6)
//   libavcodec 59.37.100 (FFmpeg 5.1.6-0+deb12u1)
//   x264 core 164 (/lib/x86_64-linux-gnu/libx264.so.164)
//   PLplot 5.15.0
// Mesa's from a bare OSMesa context (the default backend); a line says why where one is missing.
std::string library_versions();

}  // namespace toptrace::app
