#pragma once
// The 3D figures (kinds body-diagram and trace-panels): one still per variant at the figure's
// time, titled, tagged (a), (b), … when there are several, side by side in one PNG, with the
// trace data as CSV (panel,t_s,x,y,z,angle_to_k_deg,axis: the tip of the traced axis — R3, or
// z(t) for a body whose centre of mass is off R3, or [view.trace].axis — its angle to k, and
// which axis it is: "R1", "R2", "R3", "com").
#include <filesystem>

#include "figures/figure_input.hpp"
#include "figures/figure_record.hpp"
#include "util/image.hpp"

namespace toptrace::figures {

// Writes <name>.png and <name>.csv into `dir`.
FigureRecord make_3d_panels(const FigureInput& in, const std::filesystem::path& dir);

// The figure's picture with each panel `panel_width` × `panel_height` px (0: the scene's
// [render].size): what make_3d_panels writes, for the golden library at a small size.
Image draw_3d_panels(const FigureInput& in, int panel_width = 0, int panel_height = 0);

// The time a panel's still shows: [figure].at, else for an awakened top the time of its first
// θmax (an16), else 0 for a body diagram and the duration for trace panels.
double still_time(const scene::FigureDef& def, const scene::Scene& variant);

}  // namespace toptrace::figures
