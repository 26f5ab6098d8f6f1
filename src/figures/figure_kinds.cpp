#include "figures/figure_kinds.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "figures/equivalence_file.hpp"
#include "figures/motion_viewer.hpp"
#include "figures/observable_figure.hpp"
#include "figures/panels_3d.hpp"
#include "figures/plots_2d.hpp"
#include "figures/video_figure.hpp"
#include "plot/output.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;
using scene::FigureKind;

int even_pixels(double x) {
  return std::max(2, 2 * static_cast<int>(std::lround(x / 2)));
}

// A 2D figure drawn for `width_px`, the height following its proportions.
template <plot::Figure (*Plot)(const FigureInput&)>
std::optional<Image> plot_picture(const FigureInput& in, int width_px) {
  const plot::Figure figure = Plot(in);
  return plot::render_rgba(figure, width_px,
                           even_pixels(width_px * figure.height_pt / figure.width_pt));
}

// The 3D panels side by side at a panel size that makes the sheet `width_px` wide.
std::optional<Image> panels_picture(const FigureInput& in, int width_px) {
  const int n = static_cast<int>(in.variants.size());
  const int cols = in.def().columns > 0 ? std::min(in.def().columns, n) : n;
  const options::RenderOptions& ro = in.variants.front().rendering.render;
  const int w = even_pixels(static_cast<double>(width_px) / cols);
  return draw_3d_panels(in, w, even_pixels(w * static_cast<double>(ro.height) / ro.width));
}

// The kinds' make functions under one signature.
template <FigureRecord (*Make)(const FigureInput&, const fs::path&)>
FigureRecord make_plain(const FigureInput& in, const fs::path& dir, FigureMakeContext&) {
  return Make(in, dir);
}

FigureRecord make_video_figure(const FigureInput& in, const fs::path& dir,
                               FigureMakeContext& context) {
  return make_video(in, dir, context.quiet, context.interrupted);
}

// The files of each kind, as its make() names them: NAME and the extensions.
std::vector<std::string> panels_files(const FigureInput& in) {
  const std::string& name = in.def().name;
  return {name + ".png", name + ".pdf", name + ".svg", name + ".csv"};
}

std::vector<std::string> plot_files(const FigureInput& in) {
  std::vector<std::string> files;
  for (plot::Format format : kPlotFormats) files.push_back(in.def().name + plot::extension(format));
  files.push_back(in.def().name + ".csv");
  return files;
}

std::vector<std::string> video_files(const FigureInput& in) {
  std::vector<std::string> files = {in.def().name + ".mp4"};
  for (std::string& file : motion_view_files(in.def().name)) files.push_back(std::move(file));
  return files;
}

std::vector<std::string> equivalence_files(const FigureInput& in) {
  return {in.def().name + ".json"};
}

constexpr std::array<FigureKindDrawer, scene::kFigureKindCount> kDrawers = {{
    {FigureKind::BodyDiagram, make_plain<make_3d_panels>, panels_files, panels_picture,
     PageRole::Picture, ""},
    {FigureKind::TracePanels, make_plain<make_3d_panels>, panels_files, panels_picture,
     PageRole::Picture, ""},
    {FigureKind::Potential, make_plain<make_potential>, plot_files, plot_picture<potential_plot>,
     PageRole::Picture, ""},
    {FigureKind::Frequency, make_plain<make_frequency>, plot_files, plot_picture<frequency_plot>,
     PageRole::Picture, ""},
    {FigureKind::Video, make_video_figure, video_files, nullptr, PageRole::Video, ""},
    {FigureKind::Equivalence, make_plain<make_equivalence>, equivalence_files, nullptr,
     PageRole::Data, "The textbook Lagrangian (ss7.1): one motion, three ways"},
    {FigureKind::Series, make_plain<make_series>, plot_files, plot_picture<series_plot>,
     PageRole::Picture, ""},
    {FigureKind::Phase, make_plain<make_phase>, plot_files, plot_picture<phase_plot>,
     PageRole::Picture, ""},
}};

// (Not `make != nullptr` too: under -fsanitize=undefined GCC does not fold a function's address
// compared with null, so that check is the FigureKinds test's.)
constexpr bool drawers_follow_the_enum() {
  for (std::size_t i = 0; i < kDrawers.size(); ++i)
    if (static_cast<std::size_t>(kDrawers[i].kind) != i) return false;
  return true;
}
static_assert(drawers_follow_the_enum(),
              "kDrawers[i] must draw scene::FigureKind i: one entry per kind, in its order");

}  // namespace

const FigureKindDrawer& figure_kind_drawer(scene::FigureKind kind) {
  return kDrawers.at(static_cast<std::size_t>(kind));
}

}  // namespace toptrace::figures
