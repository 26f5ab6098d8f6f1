#include "figures/figure_picture.hpp"

#include "figures/figure_kinds.hpp"

namespace toptrace::figures {

std::optional<Image> figure_picture(const FigureInput& in, int width_px) {
  const FigureKindDrawer& drawer = figure_kind_drawer(in.def().kind);
  if (!drawer.picture) return std::nullopt;
  return drawer.picture(in, width_px);
}

}  // namespace toptrace::figures
