#pragma once
// equivalence.json (kind equivalence): the scene's motion run three ways (physics/
// euler_equivalence.hpp) — (hb8, hb9), the paper's (ss6.1–ss6.3), the textbook (ss7.1) in a lab
// frame with e3 = k — and, for contrast, the textbook potential in the paper's frame; R3 compared
// in the k frame, the largest differences reported with what they mean.
#include <filesystem>

#include "figures/figure_input.hpp"
#include "figures/figure_record.hpp"

namespace toptrace::figures {

FigureRecord make_equivalence(const FigureInput& in, const std::filesystem::path& dir);

}  // namespace toptrace::figures
