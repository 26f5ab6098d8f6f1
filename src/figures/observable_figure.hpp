#pragma once
// Plots of any observable (physics/observable_registry.hpp), integrated from each variant's
// scene and sampled every [simulation].dt (default: the duration / 1000) from the integrator's
// dense output, the same numbers `toptrace simulate --columns` prints:
// - series: y = ["theta", "phi_dot", …] against time, one panel each, stacked and sharing the
//   time axis, one curve per variant;
// - phase: y against x (x = "theta", y = "theta_dot"), one curve per variant, t = 0 marked.
// Angles are plotted in degrees, rates in rad/s, time in s, energy in J; energy_error on a log
// axis, which shows its samples > 0 only (it is 0 at t = 0 by definition; the page says how many
// were left out). Written as PNG, PDF and SVG with <name>.csv, header exactly panel,curve,x,y
// (one row per sample and curve, in the plotted units), and the axes' units in figures.json.
#include <filesystem>

#include "figures/figure_input.hpp"
#include "figures/figure_record.hpp"
#include "plot/figure.hpp"

namespace toptrace::figures {

plot::Figure series_plot(const FigureInput& in);
FigureRecord make_series(const FigureInput& in, const std::filesystem::path& dir);

plot::Figure phase_plot(const FigureInput& in);
FigureRecord make_phase(const FigureInput& in, const std::filesystem::path& dir);

}  // namespace toptrace::figures
