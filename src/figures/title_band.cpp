#include "figures/title_band.hpp"

#include <algorithm>
#include <cmath>

#include "plot/text_measure.hpp"
#include "util/markup.hpp"

namespace toptrace::figures {
namespace {

constexpr double kSizeOfLabel = 1.05;   // the title and tag font, × label size
constexpr double kTopOfLabel = 0.45;    // the first line's top, × label size
constexpr double kMarginOfLabel = 0.8;  // the tag's left edge, × label size
constexpr double kGapOfSize = 0.5;      // between the tag and the title, × font size
constexpr double kLineOfSize = 1.2;     // line pitch, × font size

double width_of(const plot::TextMeasurer& m, const std::string& text, double size_px) {
  if (text.empty()) return 0;
  return m.measure(text, size_px).width;  // the title is markup (util/markup.hpp)
}

struct Split {
  std::vector<std::string> lines;
  double widest = 0;  // px at the size measured
};

// The title on one line, or in two: after a comma where both halves fit (a title reads in its
// clauses), else at the space that makes the longer half shortest.
Split best_lines(const plot::TextMeasurer& m, const std::string& title, double size_px,
                 double room) {
  Split one{{title}, width_of(m, title, size_px)};
  if (one.widest <= room) return one;
  Split best = one, best_comma = one;
  for (std::size_t at = title.find(' '); at != std::string::npos; at = title.find(' ', at + 1)) {
    const std::string a = title.substr(0, at), b = title.substr(at + 1);
    if (markup_problem(a) || markup_problem(b)) continue;  // not inside a group: x_{a b}
    const double widest = std::max(width_of(m, a, size_px), width_of(m, b, size_px));
    if (widest < best.widest) best = {{a, b}, widest};
    if (a.ends_with(',') && widest <= room && widest < best_comma.widest)
      best_comma = {{a, b}, widest};
  }
  return best_comma.lines.size() == 2 ? best_comma : best;
}

}  // namespace

int title_band_height(std::size_t lines, double title_size_px, double label_size_px) {
  const double extra = lines > 1 ? 0.5 * kLineOfSize * title_size_px * (lines - 1) : 0;
  return 2 * static_cast<int>(std::lround(1.1 * label_size_px + extra));
}

TitleBandLayout layout_title_band(const std::string& title, const std::string& tag, int width_px,
                                  double label_size_px, double most_title_size_px) {
  const plot::TextMeasurer measure;
  TitleBandLayout b;
  b.tag = tag;
  b.tag_size_px = kSizeOfLabel * label_size_px;
  const double top = kTopOfLabel * label_size_px, w = width_px;
  if (!tag.empty()) {
    // In a narrow panel the tag keeps to its left fifth, shrunk if need be.
    const double x0 = std::min(kMarginOfLabel * label_size_px, 0.05 * w);
    const double natural = width_of(measure, tag, b.tag_size_px), most = 0.2 * w - x0;
    if (natural > most) b.tag_size_px *= std::max(0.0, most / natural) * 0.99;
    b.tag_box = {x0, top, x0 + width_of(measure, tag, b.tag_size_px),
                 top + kLineOfSize * b.tag_size_px};
  }
  // A centred line must clear the tag on the left, hence as much on the right.
  const double side = tag.empty() ? 0.4 * label_size_px : b.tag_box.x1 + kGapOfSize * b.tag_size_px;
  const double room = std::max(0.0, w - 2 * side);
  b.title_size_px = kSizeOfLabel * label_size_px;
  if (most_title_size_px > 0) b.title_size_px = std::min(b.title_size_px, most_title_size_px);
  if (!title.empty()) {
    Split split = best_lines(measure, title, b.title_size_px, room);
    // Still too wide: shrink until the widest line fits (text extents scale with the size,
    // up to rounding, which the second pass takes up).
    for (int pass = 0; pass < 4 && split.widest > room; ++pass) {
      b.title_size_px *= room > 0 ? 0.99 * room / split.widest : 0.0;
      if (b.title_size_px <= 0) break;
      split.widest = 0;
      for (const std::string& line : split.lines)
        split.widest = std::max(split.widest, width_of(measure, line, b.title_size_px));
    }
    if (b.title_size_px > 0) {
      b.lines = split.lines;
      for (std::size_t k = 0; k < b.lines.size(); ++k) {
        const double lw = width_of(measure, b.lines[k], b.title_size_px);
        const double y0 = top + k * kLineOfSize * b.title_size_px;
        b.line_boxes.push_back(
            {0.5 * (w - lw), y0, 0.5 * (w + lw), y0 + kLineOfSize * b.title_size_px});
      }
    }
  }
  b.height_px = title_band_height(b.lines.size(), b.title_size_px, label_size_px);
  return b;
}

}  // namespace toptrace::figures
