#pragma once
// Legends through PLplot's pllegend: the entries of a panel, their measured size, drawing.
#include <vector>

#include "plot/layout.hpp"
#include "plot/plplot_colors.hpp"
#include "plot/plplot_session.hpp"

namespace toptrace::plot {

// Curves, then reference lines, then markers that have legend text, in their order.
std::vector<LegendEntry> legend_entries(const Panel& panel);

// Sets legend.width_pt / height_pt as pllegend sizes them (draws on the session's page: use a
// scratch surface). `page_width_pt`, `page_height_pt`: the session's page.
void measure_legend(PlplotSession& session, const Fonts& fonts, int page_width_pt,
                    int page_height_pt, LegendLayout& legend);

// Draws the legend with its top-left corner at legend.rect's, the panel's viewport current.
void draw_legend(PlplotSession& session, ColorTable& colors, const Fonts& fonts, const PageMap& map,
                 const LegendLayout& legend);

}  // namespace toptrace::plot
