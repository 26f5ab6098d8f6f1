#pragma once
// viewer.js, the page's interactive 3D view of each video (three.js r111, classic scripts, so
// the page works opened from file://): it loads NAME.viewer.js's model and numbers, orbits,
// plays, scrubs in simulated seconds and shows the HUD's numbers at the shown time. It computes
// no physics: every number it shows comes with the model.
#include <string_view>

namespace toptrace::figures {

std::string_view viewer_script();

}  // namespace toptrace::figures
