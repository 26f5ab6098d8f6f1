#pragma once
// Opens a page in a real browser for tests: headless Chromium (Debian's `chromium`, which
// scripts/install-deps.sh test installs) loads a local page and a probe expression is awaited in
// it, over the DevTools protocol on a pipe (--remote-debugging-pipe). The clock is the real one: a
// probe that waits for a video to decode waits for the media pipeline, however loaded the
// machine (a virtual-time budget ran out before the decoder on a busy CI machine). Tests skip,
// saying why, only where Chromium is not installed.
#include <filesystem>
#include <string>
#include <vector>

namespace toptrace::testing {

// The Chromium binary, or "" when it is not installed.
std::string chromium_binary();

struct ProbeResult {
  bool ok = false;    // the expression's promise resolved to a string, `value`
  std::string value;  // that string
  std::string error;  // otherwise: what went wrong (the browser, the protocol or the page)
  // What the page reported as errors while it loaded and the probe ran: console.error calls,
  // uncaught exceptions, and the browser's own error log entries (a file that did not load).
  std::vector<std::string> console_errors;
};

// Opens `page` (a local file) in `browser` with a fresh profile folder `profile`, waits for its
// load event, then evaluates `expression` in it and awaits the promise it gives (a string).
// File pages may read each other; videos may play without a gesture. Gives up after
// `timeout_s` seconds of wall time in all. `extra_args` go to the browser's command line (e.g.
// "--use-angle=swiftshader" for WebGL on the CPU).
ProbeResult probe_page(const std::string& browser, const std::filesystem::path& page,
                       const std::filesystem::path& profile, const std::string& expression,
                       int timeout_s = 120, const std::vector<std::string>& extra_args = {});

}  // namespace toptrace::testing
