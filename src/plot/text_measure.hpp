#pragma once
// The size of a label before PLplot draws it, for the layout: cairo's own text extents of
// DejaVu Sans (the font PLplot's cairo driver is told to use), run by run.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "plot/markup.hpp"

namespace toptrace::plot {

// Ink extents in points, relative to PLplot's reference point of a string (its left end for
// width, its vertical middle for above/below; see geometry.hpp).
struct TextBox {
  double width = 0.0;
  double above = 0.0;  // how far the ink reaches above the reference point
  double below = 0.0;  // and below it
  double height() const { return above + below; }
};

class TextMeasurer {
 public:
  TextMeasurer();
  ~TextMeasurer();
  TextMeasurer(const TextMeasurer&) = delete;
  TextMeasurer& operator=(const TextMeasurer&) = delete;

  TextBox measure(const std::vector<TextRun>& runs, double font_pt) const;
  TextBox measure(std::string_view markup, double font_pt) const {
    return measure(parse_markup(markup, "text"), font_pt);
  }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// How far PLplot raises (positive) or lowers a run at script `level`, in points, for a string of
// font size font_pt (mirrors the cairo driver's rise of 0.8 per level plus its centring term).
double script_rise_pt(int level, double font_pt);

}  // namespace toptrace::plot
