#pragma once
// The 2D figures, drawn by src/plot from the paper's closed forms (each checked against
// integration in tests/physics), each written as PNG, PDF and SVG with its data as CSV:
// - potential: U_eff(θ) of (an18), one curve per variant (awakened tops), each curve's least
//   value marked, and its energy level E (an14) up to θmax (an19); CSV n,theta_deg,U_eff_J.
// - frequency: α(γ) of (an33), one panel per variant (inclined tops), γ_crit and α(γ_crit)
//   marked, and where (an37) has two roots, both branches; CSV gamma_rad_s,alpha_rad_s (one
//   panel) or case,gamma_rad_s,alpha_rad_s (several).
#include <filesystem>
#include <vector>

#include "figures/figure_input.hpp"
#include "figures/figure_record.hpp"
#include "plot/figure.hpp"
#include "plot/output.hpp"

namespace toptrace::figures {

// The files of a 2D figure besides its CSV: <name>.png, .pdf, .svg.
inline const std::vector<plot::Format> kPlotFormats = {plot::Format::Png, plot::Format::Pdf,
                                                       plot::Format::Svg};

// [figure]'s plot keys applied to a kind's figure: `legend` on each panel that shows a legend
// ("auto": plot::LegendPlace::Free; "outside": beside, or below on a wide figure), xlim and ylim
// (one pair for every panel, or one per panel), the print width (the height in proportion, the
// font as it is: text keeps its size in points) and font_size.
void apply_plot_keys(const scene::FigureDef& def, plot::Figure& figure);

// How the figure's files are written: [figure] dpi (else 300), confined to `dir`.
plot::WriteOptions plot_write_options(const scene::FigureDef& def,
                                      const std::filesystem::path& dir);

// `axes` (one per panel, in the figure's order) completed with what was drawn: the plot areas,
// the limits and the legends, in pixels of the PNG written with `options`.
void record_drawn(const plot::Figure& figure, const plot::WriteOptions& options,
                  std::vector<PlotAxes>& axes);

plot::Figure potential_plot(const FigureInput& in);
FigureRecord make_potential(const FigureInput& in, const std::filesystem::path& dir);

plot::Figure frequency_plot(const FigureInput& in);
FigureRecord make_frequency(const FigureInput& in, const std::filesystem::path& dir);

}  // namespace toptrace::figures
