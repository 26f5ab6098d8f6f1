#pragma once
// index.html: one page for the whole set — every figure with the paper's caption and what it
// shows, Table 1 with the flagged entries highlighted and why, each run's invariant drift, the
// equivalence of the Euler-angle forms, the videos embedded. Relative links only, so the page
// works opened from its folder and from any copy of it.
#include <string>
#include <vector>

#include "figures/figure_record.hpp"
#include "physics/table1.hpp"

namespace toptrace::figures {

std::string figure_set_page(const std::vector<FigureRecord>& figures,
                            const std::vector<physics::Table1Row>& table1);

}  // namespace toptrace::figures
