#include "figures/figure_picture.hpp"

#include <algorithm>
#include <cmath>

#include "figures/panels_3d.hpp"
#include "figures/plots_2d.hpp"
#include "plot/output.hpp"

namespace toptrace::figures {
namespace {

int even(double x) {
  return std::max(2, 2 * static_cast<int>(std::lround(x / 2)));
}

Image plot_picture(const plot::Figure& figure, int width_px) {
  return plot::render_rgba(figure, width_px, even(width_px * figure.height_pt / figure.width_pt));
}

}  // namespace

std::optional<Image> figure_picture(const FigureInput& in, int width_px) {
  using Kind = scene::FigureDef::Kind;
  switch (in.def().kind) {
    case Kind::BodyDiagram:
    case Kind::TracePanels: {
      const int n = static_cast<int>(in.variants.size());
      const int cols = in.def().columns > 0 ? std::min(in.def().columns, n) : n;
      const options::RenderOptions& ro = in.variants.front().rendering.render;
      const int w = even(static_cast<double>(width_px) / cols);
      return draw_3d_panels(in, w, even(w * static_cast<double>(ro.height) / ro.width));
    }
    case Kind::Potential:
      return plot_picture(potential_plot(in), width_px);
    case Kind::Frequency:
      return plot_picture(frequency_plot(in), width_px);
    case Kind::Video:
    case Kind::Equivalence:
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace toptrace::figures
