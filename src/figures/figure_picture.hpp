#pragma once
// A figure of the set as one picture of a given width, drawn by the same code that writes its
// file: what the golden library guards (tests/golden), at a size that keeps the suite fast.
#include <optional>

#include "figures/figure_input.hpp"
#include "util/image.hpp"

namespace toptrace::figures {

// The figure `width_px` wide (the height follows its proportions, rounded to even): the 3D
// panels side by side at a smaller panel size, a 2D plot drawn for that width. Nothing for a
// video or the equivalence check, which are not pictures (a video's frames are guarded as a
// scene's animation frames are).
std::optional<Image> figure_picture(const FigureInput& in, int width_px);

}  // namespace toptrace::figures
