#include "plot/plplot_session.hpp"

#include <plplot.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "util/error.hpp"

namespace toptrace::plot {
namespace {

// The PLplot globals, all guarded by plplot_mutex(); see the header.
std::mutex& plplot_mutex() {
  static std::mutex mutex;
  return mutex;
}
std::string& abort_messages() {
  static std::string messages;
  return messages;
}
bool& configured() {
  static bool done = false;
  return done;
}

void record_abort(PLCHAR_VECTOR message) {
  std::string& log = abort_messages();
  if (!log.empty()) log += "; ";
  log += message ? message : "(no message)";
}

bool has_extcairo() {
  std::vector<PLCHAR_VECTOR> menu(256), names(256);
  int n = static_cast<int>(names.size());
  PLCHAR_VECTOR* menu_ptr = menu.data();
  PLCHAR_VECTOR* names_ptr = names.data();
  plgDevs(&menu_ptr, &names_ptr, &n);
  for (int i = 0; i < n; ++i)
    if (names[i] && std::strcmp(names[i], "extcairo") == 0) return true;
  return false;
}

// Once per process, under the mutex: PLplot's abort handler, and DejaVu Sans as the cairo
// driver's sans family (read from the environment at each plinit; fixed so that output does not
// depend on fontconfig's idea of "sans").
void configure_once() {
  if (configured()) return;
  if (!has_extcairo())
    throw RuntimeError(
        "PLplot's extcairo driver is not installed (Debian package plplot-driver-cairo)");
  plsabort(record_abort);
  setenv("PLPLOT_FREETYPE_SANS_FAMILY", "DejaVu Sans", 1);
  configured() = true;
}

}  // namespace

PlplotSession::PlplotSession(cairo_t* cr, int width_pt, int height_pt) : lock_(plplot_mutex()) {
  configure_once();
  abort_messages().clear();
  PLINT stream = -1;
  plmkstrm(&stream);
  if (stream < 0) throw RuntimeError("PLplot: no free stream");
  plsdev("extcairo");  // always set: without a device plinit asks on stdin
  plspage(72.0, 72.0, width_pt, height_pt, 0, 0);
  plinit();
  pl_cmd(PLESC_DEVINIT, cr);
  pladv(0);
  if (!abort_messages().empty()) {
    plend1();  // the destructor will not run
    throw RuntimeError("PLplot: " + abort_messages());
  }
}

PlplotSession::~PlplotSession() {
  plend1();
}

void PlplotSession::check() const {
  if (!abort_messages().empty()) throw RuntimeError("PLplot: " + abort_messages());
}

}  // namespace toptrace::plot
