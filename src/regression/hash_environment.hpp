#pragma once
// The environment a hash library's baselines were made in: what decides whether exact pixels
// can be expected to repeat. Held and compared here; filled from a GL context by
// gl_environment.hpp.
#include <string>

namespace toptrace::regression {

// Written for a field that could not be found out (no GL context could be made).
inline constexpr const char* kUnknown = "unknown";

struct Environment {
  std::string toptrace;     // version that recorded, e.g. "0.1.0"; "" where not recorded (golden)
  std::string mesa;         // e.g. "22.3.6", from GL_VERSION ("4.5 (Core Profile) Mesa 22.3.6")
  std::string gl_renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string gl_version;   // GL_VERSION
  std::string cpu_vendor;   // vendor_id of /proc/cpuinfo, e.g. "AuthenticAMD" (llvmpipe differs)
  std::string backend;      // "osmesa" or "egl"
  bool operator==(const Environment&) const = default;
};

// The environment of a GL context: Mesa's version is read from `gl_version`, the CPU vendor from
// /proc/cpuinfo.
Environment environment_from_gl(std::string toptrace_version, std::string backend,
                                std::string gl_renderer, std::string gl_version);

// Every GL field kUnknown: no context could be made.
Environment environment_without_gl(std::string toptrace_version);

// Exact pixels may be required: the two are equal and the GL renderer is known.
bool exact_applies(const Environment& recorded, const Environment& now);

// "toptrace 0.1.0, Mesa 22.3.6, llvmpipe (...), AuthenticAMD, osmesa": for messages.
std::string describe(const Environment& environment);

// vendor_id of the first CPU in /proc/cpuinfo; kUnknown when there is none.
std::string cpu_vendor();

}  // namespace toptrace::regression
