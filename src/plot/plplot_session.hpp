#pragma once
// The one place that owns PLplot's global state.
//
// PLplot keeps one process-wide "current stream" (and a few other globals: the abort handler,
// the cairo driver's font table), and two threads plotting at once crash it. So every PLplot
// call in toptrace happens while a PlplotSession is alive, and a session holds the one PLplot
// mutex for its whole life: this mutex is the documented exception to "no global mutable
// state". Functions that call PLplot take a `PlplotSession&` to show they run inside one.
//
// A session is one PLplot stream on the extcairo device drawing into the caller's cairo
// context: a page of width_pt × height_pt device units, one unit per point (the context's
// transformation maps points to its surface: a scale of dpi / 72 for a PNG). The context is
// flipped upside down by PLplot; wrap the session in cairo_save / cairo_restore.
#include <mutex>
#include <string>

typedef struct _cairo cairo_t;

namespace toptrace::plot {

class PlplotSession {
 public:
  // Locks the PLplot mutex and starts the stream. RuntimeError if the extcairo driver is missing
  // (Debian package plplot-driver-cairo) or PLplot refuses.
  PlplotSession(cairo_t* cr, int width_pt, int height_pt);
  ~PlplotSession();  // ends the stream, unlocks
  PlplotSession(const PlplotSession&) = delete;
  PlplotSession& operator=(const PlplotSession&) = delete;

  // RuntimeError with PLplot's message if it aborted an operation since the session began
  // (PLplot reports those on stderr and carries on; input is validated so that they do not occur).
  void check() const;

 private:
  std::unique_lock<std::mutex> lock_;
};

}  // namespace toptrace::plot
