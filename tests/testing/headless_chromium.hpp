#pragma once
// Opens a page in a real browser for tests: headless Chromium (Debian's `chromium`, which
// scripts/install-deps.sh installs) loads a local page, runs its scripts against a virtual clock
// and returns the DOM it ends with (--dump-dom), so a probe page can write what it found into
// itself. Tests skip, saying why, only where Chromium is not installed.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace toptrace::testing {

// The Chromium binary, or "" when it is not installed.
inline std::string chromium_binary() {
  for (const char* path : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (std::filesystem::exists(path)) return path;
  return "";
}

// The DOM of `page` (a local file) after its scripts ran: up to 30 s of virtual time, 120 s of
// wall time. File pages may read each other; videos may play without a gesture. `profile` is a
// fresh folder for the browser's state.
inline std::string dump_dom(const std::string& browser, const std::filesystem::path& page,
                            const std::filesystem::path& profile) {
  std::string command = "timeout 120 '" + browser;
  command +=
      "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--autoplay-policy=no-user-gesture-required --user-data-dir='";
  command += profile.string();
  command += "' --allow-file-access-from-files --virtual-time-budget=30000 --dump-dom 'file://";
  command += page.string();
  command += "' 2>/dev/null";
  std::string output;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe.get())) output += buffer;
  return output;
}

}  // namespace toptrace::testing
