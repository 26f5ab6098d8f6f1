#pragma once
// Checks a Figure before any PLplot call, so that PLplot never sees input it would abort on.
#include "plot/figure.hpp"

namespace toptrace::plot {

// Throws InputError naming the field, e.g. "figure.panels[1].curves[0]: x has 10 values but y
// has 9", "figure.panels[0].y: log axis with min = 0 (must be > 0)".
void validate_figure(const Figure& figure);

}  // namespace toptrace::plot
