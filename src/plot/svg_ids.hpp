#pragma once
// cairo numbers some SVG element ids ("surface40", "image3") with process-wide counters, so the
// same figure drawn twice in one process gives different files. This renumbers them 1, 2, …
// in order of first appearance, per prefix, which makes the SVG depend on its content only.
#include <string>

namespace toptrace::plot {

std::string normalise_svg_ids(const std::string& svg);

}  // namespace toptrace::plot
