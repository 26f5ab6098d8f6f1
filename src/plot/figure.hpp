#pragma once
// A 2D figure as plain data: a grid of panels, each with axes, curves, markers, reference lines,
// notes and a legend. Plain numbers in, no physics. Sizes are in points (1/72 inch) of the
// vector output; a PNG scales them by dpi / 72.
//
// Text (labels, titles, legend entries, notes) is UTF-8 with a small markup (plot/markup.hpp):
//   "U_{eff}(θ)"  subscript,  "x^2" / "10^{−6}"  superscript (one character or a {group}),
//   "\dot{φ}"  a dot above (φ̇; a precomposed "φ̇" works too), "\it{γ}" italic, "\bf{(a)}" bold,
//   "\_ \^ \{ \} \\"  the characters themselves. Write the minus sign as "−" (U+2212).
// Script levels add up as PLplot's do: in "e^{x_1}" the 1 is back on the base line.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace toptrace::plot {

// Straight (not premultiplied) colour, each channel 0 … 1.
struct Color {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;
  static constexpr Color rgb(std::uint32_t hex, double alpha = 1.0) {
    return {((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0, alpha};
  }
  friend bool operator==(const Color&, const Color&) = default;
};

inline constexpr Color kBlack{0.0, 0.0, 0.0, 1.0};
inline constexpr Color kWhite{1.0, 1.0, 1.0, 1.0};
inline constexpr Color kTransparent{0.0, 0.0, 0.0, 0.0};

// The default curve colours (Okabe–Ito, distinguishable with colour-blindness): the k-th curve
// of a panel without a colour of its own gets palette(k).
Color palette(std::size_t index);

// Dash patterns are PLplot's own (so that the legend's line samples match the curves); lengths
// are fixed in millimetres of the page: Dashed 1 mm / 1 mm, LongDashed 2 mm / 2 mm, DashDot
// 2.5 mm, 1 mm gap, 1 mm, 1 mm gap.
enum class Dash { Solid, Dashed, LongDashed, DashDot };

struct LineStyle {
  std::optional<Color> color{};  // nullopt: the panel's palette colour (curves) or grey (ref lines)
  double width_pt = 1.0;
  Dash dash = Dash::Solid;
};

// y(x) as a polyline. A NaN (or ±inf) in x or y breaks the line there, so branches and
// asymptotes can be drawn as one curve. A log axis refuses values ≤ 0 (validate_figure says
// which): leave them out, or write NaN where the curve is to break.
struct Curve {
  std::vector<double> x{}, y{};  // the same length
  LineStyle style;
  std::string legend{};  // empty: no legend entry
};

enum class MarkerShape { Circle, Square, Diamond, TriangleUp, TriangleDown, Cross, Plus };
enum class LabelSide { Auto, Right, Left, Above, Below };

struct Marker {
  double x = 0.0, y = 0.0;  // data coordinates
  MarkerShape shape = MarkerShape::Circle;
  bool filled = true;  // false: the outline over the panel background
  Color color = kBlack;
  double size_pt = 5.0;                    // outer diameter
  std::string label{};                     // drawn beside the marker, never over it
  LabelSide label_side = LabelSide::Auto;  // Auto: the free side that covers the least data
  std::string legend{};                    // empty: no legend entry
};

// A horizontal (y = value) or vertical (x = value) line across the panel, e.g. an energy level
// or γ = γ_crit. The label sits at the line's end inside the panel (top for vertical lines, right
// for horizontal ones), or at `label_at` (0 … 1 along the line).
struct RefLine {
  enum class Orientation { Horizontal, Vertical };
  Orientation orientation = Orientation::Vertical;
  double value = 0.0;
  LineStyle style{std::nullopt, 0.8, Dash::Dashed};
  std::string label{};
  double label_at = 1.0;
  std::string legend{};  // empty: no legend entry
};

// Free text at data coordinates; `align` 0 puts its left end at (x, y), 0.5 its centre, 1 its
// right end; the point is at the text's vertical middle. `angle_deg` turns it anticlockwise.
struct Note {
  double x = 0.0, y = 0.0;
  std::string text{};
  double align = 0.0;
  double angle_deg = 0.0;
  Color color = kBlack;
  double size_scale = 1.0;  // × the figure's font size
};

struct Axis {
  std::string label{};
  std::optional<double> min{}, max{};  // unset: from the data (curves, markers, ref lines, notes)
  double margin = 0.05;     // automatic limits: this fraction of the span added each side,
                            // then rounded out to a round number (plot/ranges.hpp nice_range)
  bool log = false;         // log10 axis; automatic limits snap out to whole decades
                            // (no margin)
  double tick_step = 0.0;   // major tick interval; 0: PLplot chooses (log: every decade)
  int minor = 0;            // minor intervals per major one; 0: PLplot chooses
  bool tick_labels = true;  // false: ticks without numbers (stacked strips sharing x)
};

enum class LegendPlace {
  None,
  Best,  // the inside corner or edge middle that covers the least data
  TopRight,
  TopLeft,
  BottomRight,
  BottomLeft,
  OutsideRight,  // beside the panel, top-aligned; the panel is narrowed to make room
  // The first inside corner or edge middle (upper right, upper left, lower right, lower left,
  // top, bottom, right, left) where the legend covers nothing drawn: no curve (every segment
  // between its samples, not only the samples), reference line, marker or label comes within
  // a quarter of the legend's font of it. Where none is free, outside: OutsideBelow on a wide
  // figure (wider than twice its height), OutsideRight otherwise.
  Free,
  OutsideBelow,  // under the panel's x label, left-aligned; the panel is shortened to make room
};

struct Legend {
  LegendPlace place = LegendPlace::Best;
  bool frame = true;
  std::optional<Color> background{};  // unset: the figure's background (white if transparent)
};

struct Panel {
  Axis x{.margin = 0.0};  // no margin along x by default
  Axis y;
  std::string title{};  // centred above the panel
  std::string tag{};    // e.g. "(a)", bold, at the panel's top-left corner
  bool grid = false;    // light grey lines at the major ticks
  std::vector<Curve> curves{};
  std::vector<Marker> markers{};
  std::vector<RefLine> lines{};
  std::vector<Note> notes{};
  Legend legend{};
};

struct Figure {
  double width_pt = 360.0;  // whole points (PLplot's page is an integer number of points)
  double height_pt = 252.0;
  int rows = 1, cols = 1;       // the panel grid, filled row by row
  std::vector<Panel> panels{};  // at most rows × cols
  double font_pt = 9.0;         // axis labels; tick labels and legend are 0.9 of it
  double axis_width_pt = 0.6;
  Color background = kWhite;  // kTransparent for a PNG or image to composite
  Color foreground = kBlack;  // axes, ticks, labels
};

}  // namespace toptrace::plot
