#pragma once
// Text beside the data (marker labels, reference-line labels, notes) and the legend, placed so
// that they cover as little data, and each other, as they can.
#include "plot/layout.hpp"
#include "plot/placement.hpp"

namespace toptrace::plot {

// Appends the panel's line labels, marker labels and notes to layout.texts (in that order) and
// their boxes to `obstacles`; marker labels in `foreground`. The layout's map must be final.
void place_texts(const Panel& panel, const Fonts& fonts, const Color& foreground,
                 const TextMeasurer& measure, PanelLayout& layout, Obstacles& obstacles);

// Sets layout.legend.rect: the requested corner, or the least covering of the inside corners
// and edge middles for LegendPlace::Best, the first free one for Free, or beside (below) the
// plot when layout.legend.outside says so. False when a Free legend found no free place: it
// then sets layout.legend.outside (OutsideBelow when `wide`, else OutsideRight), and the
// layout must be made again with the room for it.
bool place_legend(const Panel& panel, const Fonts& fonts, bool wide, PanelLayout& layout,
                  const Obstacles& obstacles);

}  // namespace toptrace::plot
