#include "plot/validate.hpp"

#include <cmath>
#include <string>

#include "plot/markup.hpp"
#include "util/error.hpp"

namespace toptrace::plot {
namespace {

constexpr std::size_t kMaxTextBytes = kMaxMarkupTextBytes;  // util/markup.hpp
constexpr std::size_t kMaxLegendEntries = 40;  // each needs its colours at once (ColorTable)

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void check_range(bool ok, const std::string& where, const std::string& what) {
  if (!ok) throw InputError(where + ": " + what);
}

void check_number(double v, double lo, double hi, const std::string& where) {
  check_range(std::isfinite(v) && v >= lo && v <= hi, where,
              num(v) + " is out of range [" + num(lo) + ", " + num(hi) + "]");
}

void check_text(const std::string& text, const std::string& where) {
  check_range(text.size() <= kMaxTextBytes, where,
              "text of " + std::to_string(text.size()) + " bytes is too long (at most " +
                  std::to_string(kMaxTextBytes) + ")");
  parse_markup(text, where);
}

void check_color(const Color& c, const std::string& where) {
  for (double v : {c.r, c.g, c.b, c.a}) check_number(v, 0.0, 1.0, where);
}

void check_style(const LineStyle& s, const std::string& where) {
  if (s.color) check_color(*s.color, where + ".color");
  check_number(s.width_pt, 0.05, 20.0, where + ".width_pt");
}

void check_axis(const Axis& a, const std::string& where) {
  check_text(a.label, where + ".label");
  if (a.min) check_range(std::isfinite(*a.min), where + ".min", "must be finite");
  if (a.max) check_range(std::isfinite(*a.max), where + ".max", "must be finite");
  if (a.min && a.max)
    check_range(*a.min < *a.max, where,
                "min = " + num(*a.min) + " must be below max = " + num(*a.max));
  if (a.log) {
    if (a.min)
      check_range(*a.min > 0, where, "log axis with min = " + num(*a.min) + " (must be > 0)");
    if (a.max)
      check_range(*a.max > 0, where, "log axis with max = " + num(*a.max) + " (must be > 0)");
  }
  check_number(a.margin, 0.0, 1.0, where + ".margin");
  check_range(std::isfinite(a.tick_step) && a.tick_step >= 0, where + ".tick_step",
              num(a.tick_step) + " must be ≥ 0 (0: automatic)");
  check_range(a.minor >= 0 && a.minor <= 20, where + ".minor",
              std::to_string(a.minor) + " is out of range [0, 20]");
}

// A finite value ≤ 0 has no place on a log axis: refused, not silently dropped (a NaN breaks a
// curve where a caller means to leave a value out).
void check_log_value(bool log, double v, const std::string& where) {
  check_range(!log || !std::isfinite(v) || v > 0, where,
              num(v) +
                  " on a log axis, which shows values > 0 only (leave it out, or NaN to break "
                  "the curve there)");
}

void check_log_curve(const Panel& p, const Curve& c, const std::string& where) {
  if (!p.x.log && !p.y.log) return;
  for (std::size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
    check_log_value(p.x.log, c.x[i], where + ".x[" + std::to_string(i) + "]");
    check_log_value(p.y.log, c.y[i], where + ".y[" + std::to_string(i) + "]");
  }
}

void check_panel(const Panel& p, const std::string& where) {
  check_axis(p.x, where + ".x");
  check_axis(p.y, where + ".y");
  check_text(p.title, where + ".title");
  check_text(p.tag, where + ".tag");
  for (std::size_t i = 0; i < p.curves.size(); ++i) {
    const Curve& c = p.curves[i];
    const std::string w = where + ".curves[" + std::to_string(i) + "]";
    check_range(
        c.x.size() == c.y.size(), w,
        "x has " + std::to_string(c.x.size()) + " values but y has " + std::to_string(c.y.size()));
    check_style(c.style, w + ".style");
    check_text(c.legend, w + ".legend");
    check_log_curve(p, c, w);
  }
  for (std::size_t i = 0; i < p.markers.size(); ++i) {
    const Marker& m = p.markers[i];
    const std::string w = where + ".markers[" + std::to_string(i) + "]";
    check_range(std::isfinite(m.x) && std::isfinite(m.y), w, "position must be finite");
    check_log_value(p.x.log, m.x, w + ".x");
    check_log_value(p.y.log, m.y, w + ".y");
    check_color(m.color, w + ".color");
    check_number(m.size_pt, 0.5, 50.0, w + ".size_pt");
    check_text(m.label, w + ".label");
    check_text(m.legend, w + ".legend");
  }
  for (std::size_t i = 0; i < p.lines.size(); ++i) {
    const RefLine& l = p.lines[i];
    const std::string w = where + ".lines[" + std::to_string(i) + "]";
    check_range(std::isfinite(l.value), w + ".value", "must be finite");
    check_log_value(l.orientation == RefLine::Orientation::Vertical ? p.x.log : p.y.log, l.value,
                    w + ".value");
    check_style(l.style, w + ".style");
    check_number(l.label_at, 0.0, 1.0, w + ".label_at");
    check_text(l.label, w + ".label");
    check_text(l.legend, w + ".legend");
  }
  for (std::size_t i = 0; i < p.notes.size(); ++i) {
    const Note& n = p.notes[i];
    const std::string w = where + ".notes[" + std::to_string(i) + "]";
    check_range(std::isfinite(n.x) && std::isfinite(n.y), w, "position must be finite");
    check_number(n.align, 0.0, 1.0, w + ".align");
    check_number(n.angle_deg, -360.0, 360.0, w + ".angle_deg");
    check_number(n.size_scale, 0.3, 4.0, w + ".size_scale");
    check_color(n.color, w + ".color");
    check_text(n.text, w + ".text");
  }
  if (p.legend.background) check_color(*p.legend.background, where + ".legend.background");
  std::size_t entries = 0;
  for (const Curve& c : p.curves) entries += !c.legend.empty();
  for (const Marker& m : p.markers) entries += !m.legend.empty();
  for (const RefLine& l : p.lines) entries += !l.legend.empty();
  check_range(
      entries <= kMaxLegendEntries, where + ".legend",
      std::to_string(entries) + " entries (at most " + std::to_string(kMaxLegendEntries) + ")");
}

}  // namespace

void validate_figure(const Figure& f) {
  check_number(f.width_pt, 36.0, 14400.0, "figure.width_pt");
  check_number(f.height_pt, 36.0, 14400.0, "figure.height_pt");
  check_range(f.rows >= 1 && f.rows <= 20 && f.cols >= 1 && f.cols <= 20, "figure",
              "rows = " + std::to_string(f.rows) + ", cols = " + std::to_string(f.cols) +
                  " (each must be in [1, 20])");
  check_range(!f.panels.empty(), "figure.panels", "no panels");
  check_range(f.panels.size() <= static_cast<std::size_t>(f.rows * f.cols), "figure.panels",
              std::to_string(f.panels.size()) + " panels do not fit a " + std::to_string(f.rows) +
                  " × " + std::to_string(f.cols) + " grid");
  check_number(f.font_pt, 3.0, 48.0, "figure.font_pt");
  check_number(f.axis_width_pt, 0.05, 5.0, "figure.axis_width_pt");
  check_color(f.background, "figure.background");
  check_color(f.foreground, "figure.foreground");
  for (std::size_t i = 0; i < f.panels.size(); ++i)
    check_panel(f.panels[i], "figure.panels[" + std::to_string(i) + "]");
}

}  // namespace toptrace::plot
