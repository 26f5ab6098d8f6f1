#pragma once
// What the figure set made of one scene in scenes/paper/: its files, the runs behind it and the
// numbers it marks. The page (index.html) and the manifest (figures.json) are written from these.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "physics/invariants.hpp"
#include "scene/scene.hpp"

namespace toptrace::figures {

// One simulated motion behind a figure (a panel, a video).
struct RunRecord {
  std::string title;                         // "n = 10 rev/s"
  bool title_is_markup = false;              // title is markup ([figure].titles of a 3D figure)
  std::string integrator;                    // "adaptive", …
  double duration = 0;                       // simulated, s
  physics::InvariantDrift drift;             // over the samples drawn
  std::string traced_axis = "R3";            // what its trace and θ describe: R1, R2, R3, com
  std::array<double, 2> theta_bounds_deg{};  // θ1, θ2: the traced axis' angle to k, deg
  bool bounds_from_cubic = false;  // θ1, θ2 are the roots of the cubic in cos θ (a Lagrange
                                   // top's R3); else the integrated motion's extremes
};

// A number the figure marks or is checked by, e.g. θmax of a panel or γ_crit of a case.
struct Mark {
  std::string figure_panel;  // "n = 10", "A", "" for the whole figure
  std::string name;          // "theta_max_deg", "gamma_crit_rad_s", …
  double value = 0;
};

// What a plot of observables shows along its axes (figures.json "axes"): names as the
// observable registry has them, units as plotted.
struct PlotAxes {
  std::string panel;      // the panel: its y observable ("theta"), or "theta_dot(theta)"
  std::string x, x_unit;  // "t", "s"
  std::string y, y_unit;  // "theta", "deg"
  bool x_log = false, y_log = false;
  // What was drawn (plot::drawn_panels): the plot area, left, top, right, bottom in pixels of
  // the PNG (origin top left); the limits drawn in the plotted units; the legend's box in the
  // same pixels, or none.
  std::array<double, 4> plot_area_px{};
  std::array<double, 2> x_range{}, y_range{};
  std::optional<std::array<double, 4>> legend_px{};
};

struct FigureRecord {
  std::string name;     // "fig-awakened": the stem of its files
  std::string label;    // the paper's label, e.g. "Awak_1"
  std::string caption;  // the paper's caption
  std::string shows;    // what it shows and by which equations
  std::string scene;    // the scene file it came from
  scene::FigureDef::Kind kind = scene::FigureDef::Kind::TracePanels;
  std::vector<std::string> files;  // written, relative to the set folder; the first is shown
  std::vector<RunRecord> runs;
  std::vector<Mark> marks;
  std::vector<std::string> notes;  // sentences for the page, beyond `shows`
  std::vector<PlotAxes> axes;      // plots of observables only
};

}  // namespace toptrace::figures
