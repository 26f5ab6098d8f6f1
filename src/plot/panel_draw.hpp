#pragma once
// One panel drawn by PLplot from its layout.
#include "plot/figure.hpp"
#include "plot/layout.hpp"
#include "plot/plplot_colors.hpp"
#include "plot/plplot_session.hpp"

namespace toptrace::plot {

// Everything, or the static part of a revealed chart: no curves and no markers.
enum class Content { Everything, Static };

// Order: grid, reference lines, curves, markers, axes with ticks and labels, titles, texts,
// legend.
void draw_panel(PlplotSession& session, ColorTable& colors, const Figure& figure,
                const Panel& panel, const Layout& layout, const PanelLayout& pl, Content content);

}  // namespace toptrace::plot
