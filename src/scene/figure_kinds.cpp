#include "scene/figure_kinds.hpp"

#include <array>
#include <string>
#include <variant>

#include "scene/scene.hpp"
#include "util/error.hpp"

namespace toptrace::scene {
namespace {

// The [figure] keys each kind takes (name and kind are every kind's).
constexpr std::array<std::string_view, 4> kStillKeys = {"at", "columns", "titles", "vary"};
// The 2D kinds also take the plot's keys: legend, xlim, ylim, width, dpi, font_size.
constexpr std::array<std::string_view, 7> kCurveKeys = {"vary",  "legend", "xlim",     "ylim",
                                                        "width", "dpi",    "font_size"};
constexpr std::array<std::string_view, 8> kCasePanelKeys = {
    "titles", "vary", "legend", "xlim", "ylim", "width", "dpi", "font_size"};
constexpr std::array<std::string_view, 0> kNoKeys = {};
constexpr std::array<std::string_view, 10> kSeriesKeys = {
    "y", "labels", "titles", "vary", "legend", "xlim", "ylim", "width", "dpi", "font_size"};
constexpr std::array<std::string_view, 11> kPhaseKeys = {
    "x", "y", "labels", "titles", "vary", "legend", "xlim", "ylim", "width", "dpi", "font_size"};

// Every variant must be the preset motion T names (its closed form is what the kind draws).
template <class ClosedFormT>
void require_motion(const Scene& scene, const std::vector<Scene>& variants, std::string_view kind,
                    std::string_view motion) {
  for (std::size_t i = 0; i < variants.size(); ++i)
    if (!std::holds_alternative<ClosedFormT>(variants[i].closed_form))
      throw InputError(scene.source.string() + ": figure \"" + scene.figure->name +
                       "\" (kind = \"" + std::string(kind) + "\") needs motion = \"" +
                       std::string(motion) + "\" in every variant; variant " + std::to_string(i) +
                       " is \"" + std::string(motion_name(variants[i].motion)) + "\"");
}

void require_awakened(const Scene& scene, const std::vector<Scene>& variants) {
  require_motion<physics::AwakenedTop>(scene, variants, "potential", "awakened");
}

void require_inclined(const Scene& scene, const std::vector<Scene>& variants) {
  require_motion<physics::InclinedTop>(scene, variants, "frequency", "inclined");
}

constexpr std::array<FigureKindSpec, kFigureKindCount> kSpecs = {{
    {FigureKind::BodyDiagram, "body-diagram", kStillKeys, FigurePanels::PerVariant, nullptr, true},
    {FigureKind::TracePanels, "trace-panels", kStillKeys, FigurePanels::PerVariant, nullptr, true},
    {FigureKind::Potential, "potential", kCurveKeys, FigurePanels::One, require_awakened},
    {FigureKind::Frequency, "frequency", kCasePanelKeys, FigurePanels::PerVariant, require_inclined,
     true},
    {FigureKind::Video, "video", kNoKeys, FigurePanels::One, nullptr},
    {FigureKind::Equivalence, "equivalence", kNoKeys, FigurePanels::One, nullptr},
    {FigureKind::Series, "series", kSeriesKeys, FigurePanels::PerObservable, nullptr, true},
    {FigureKind::Phase, "phase", kPhaseKeys, FigurePanels::One, nullptr, true},
}};

constexpr bool specs_follow_the_enum() {
  for (std::size_t i = 0; i < kSpecs.size(); ++i)
    if (static_cast<std::size_t>(kSpecs[i].kind) != i) return false;
  return true;
}
static_assert(specs_follow_the_enum(), "kSpecs[i] must describe FigureKind i");

}  // namespace

std::span<const FigureKindSpec> figure_kind_specs() {
  return kSpecs;
}

const FigureKindSpec& figure_kind_spec(FigureKind kind) {
  return kSpecs.at(static_cast<std::size_t>(kind));
}

std::string_view figure_kind_name(FigureKind kind) {
  return figure_kind_spec(kind).name;
}

}  // namespace toptrace::scene
