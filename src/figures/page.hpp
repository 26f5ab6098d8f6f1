#pragma once
// index.html: one page for the whole set — every figure with its source's caption and what it
// shows, Table 1 (where the set has it) with the flagged entries highlighted and why, each run's
// invariant drift, the equivalence of the Euler-angle forms, the videos embedded. Relative links
// only, so the page works opened from its folder and from any copy of it.
#include <string>
#include <string_view>
#include <vector>

#include "figures/figure_record.hpp"
#include "physics/table1.hpp"
#include "scene/figure_set_file.hpp"

namespace toptrace::figures {

// What the page says about the set as a whole: the folder's figures.toml (title, source, intro,
// Table 1, order) and the folder the scenes came from, as the user named it.
struct PageInfo {
  scene::FigureSetFile set;
  std::string scenes_dir = "scenes";
};

// Figures in the order of set.order (figure names, "table1"), then the rest by name; the Data
// kinds after them and the videos last (figures/figure_kinds.hpp). Table 1 only where
// set.table1, where set.order puts it (else after the figures).
std::string figure_set_page(const std::vector<FigureRecord>& figures,
                            const std::vector<physics::Table1Row>& table1,
                            const PageInfo& info = {});

// One video's 3D view as the page has it (viewer.js fills it from window.toptraceModels[name]),
// and the page's style: for a page of a single view (the Python package's Scene.view()).
std::string motion_viewer_markup(const std::string& name);
std::string_view figure_page_style();

}  // namespace toptrace::figures
