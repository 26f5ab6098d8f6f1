#pragma once
// Text sizes are given for an image 720 px high; a frame of another height draws them at the
// same share of its height (22 px labels are 66 px at 2160 px and 9 px at 240 px), never below
// 9 px (or the size given, if smaller) so that small pictures stay legible.
#include "options/view_options.hpp"

namespace toptrace::viz {

inline constexpr double kReferenceHeightPx = 720;
inline constexpr float kSmallestTextPx = 9;

// `px` (given for 720 px) at an image `image_height` px high.
float scaled_text_px(float px, int image_height);
// The view with its label, HUD and caption sizes scaled for the image height.
options::ViewOptions scaled_for_image(options::ViewOptions view, int image_height);

}  // namespace toptrace::viz
