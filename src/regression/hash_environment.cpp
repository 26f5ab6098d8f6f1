#include "regression/hash_environment.hpp"

#include <fstream>
#include <utility>

#include "util/trim.hpp"

namespace toptrace::regression {
Environment environment_from_gl(std::string toptrace_version, std::string backend,
                                std::string gl_renderer, std::string gl_version) {
  Environment env;
  env.toptrace = std::move(toptrace_version);
  env.backend = std::move(backend);
  env.gl_renderer = std::move(gl_renderer);
  env.gl_version = std::move(gl_version);
  env.cpu_vendor = cpu_vendor();
  if (const auto mesa = env.gl_version.find("Mesa "); mesa != std::string::npos)
    env.mesa = trimmed(env.gl_version.substr(mesa + 5));
  return env;
}

Environment environment_without_gl(std::string toptrace_version) {
  return {std::move(toptrace_version), kUnknown, kUnknown, kUnknown, cpu_vendor(), kUnknown};
}

bool exact_applies(const Environment& recorded, const Environment& now) {
  return recorded == now && !now.gl_renderer.empty() && now.gl_renderer != kUnknown;
}

std::string describe(const Environment& e) {
  std::string text = e.toptrace.empty() ? "" : "toptrace " + e.toptrace + ", ";
  return text + "Mesa " + (e.mesa.empty() ? "?" : e.mesa) + ", " + e.gl_renderer + ", " +
         e.cpu_vendor + ", " + e.backend;
}

std::string cpu_vendor() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("vendor_id", 0) == 0)
      if (const auto colon = line.find(':'); colon != std::string::npos)
        return trimmed(line.substr(colon + 1));
  return kUnknown;
}

}  // namespace toptrace::regression
