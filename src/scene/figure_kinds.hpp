#pragma once
// The figure kinds a scene's [figure] may name, and what the scene layer knows of each: its
// name, the [figure] keys it takes and what it needs of its variants. What a kind draws and
// records is its drawer in src/figures (figures/figure_kinds.hpp), registered in one table
// indexed by FigureKind and checked against this one at compile time. How to add a kind:
// docs/figure-kinds.md.
#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace toptrace::scene {

struct Scene;

// In the order users see them listed; the drawer table follows the same order.
enum class FigureKind {
  BodyDiagram,  // 3D stills at t = at of the body with its axes, centre of mass and gravity
  TracePanels,  // 3D stills of the traced axis from t = 0 to `at`, one panel per variant
  Potential,    // U_eff(θ) of (an18), one curve per variant (an awakened top)
  Frequency,    // α(γ) of (an33), one panel per variant (an inclined top)
  Video,        // the animation as <name>.mp4, with [animation] and [render]
  Equivalence,  // <name>.json: the motion by (hb8, hb9), (ss6) and (ss7.1) in a k frame
  Series,       // observables y = [..] against time, one panel each, one curve per variant
  Phase,        // one observable against another (x, y), one curve per variant
};
inline constexpr std::size_t kFigureKindCount = 8;

// How many [figure].titles a kind takes: one per variant (its panels), one per y (series), one.
enum class FigurePanels { PerVariant, PerObservable, One };

struct FigureKindSpec {
  FigureKind kind;
  std::string_view name;                   // kind = "..."
  std::span<const std::string_view> keys;  // the [figure] keys it takes beyond name and kind
  FigurePanels panels;
  // Refuses (InputError naming the file and figure) variants the kind cannot draw, e.g. a
  // potential of a top that is not awakened; nullptr: it draws any.
  void (*check_variants)(const Scene& scene, const std::vector<Scene>& variants);
  // Its titles and curve labels are drawn by the plot layer, in its markup (util/markup.hpp): the
  // scene's check parses them as the plot will. Otherwise (3D panels) they are plain text.
  bool texts_are_markup = false;
};

// The files a figure set writes besides its figures' (and the folder's figures.toml): no figure
// may take one of their stems as its name.
inline constexpr std::array<std::string_view, 5> kFigureSetFiles = {
    "table1.md", "table1.csv", "table1.json", "figures.json", "index.html"};

// Every kind, indexed by FigureKind.
std::span<const FigureKindSpec> figure_kind_specs();
const FigureKindSpec& figure_kind_spec(FigureKind kind);
std::string_view figure_kind_name(FigureKind kind);

}  // namespace toptrace::scene
