// libFuzzer target: one scene of a figure set, read and validated as `check` and `figures` read
// it (figures::parse_figure_input: the scene, its caption, every variant, the kind's checks of
// the variants). The one expected failure is InputError naming the file. A figure that is read
// keeps the promise that the drawers refuse nothing more: the caption's parts within their
// bounds; 1 to 16 variants, each a scene the physics takes; and where the kind draws its texts
// through the plot, every label, title and variant-made legend at most kMaxMarkupTextBytes and
// valid markup (util/markup.hpp, the parser the plot uses).
// Build and run: scripts/fuzz.sh figure_scene SECONDS (docs/robustness.md).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "figures/figure_input.hpp"
#include "physics/body.hpp"
#include "scene/figure_kinds.hpp"
#include "util/error.hpp"
#include "util/markup.hpp"

namespace {

bool figure_text_drawable(const std::string& text) {
  return text.size() <= toptrace::kMaxMarkupTextBytes && !toptrace::markup_problem(text);
}

void check_figure_input(const toptrace::figures::FigureInput& in) {
  using toptrace::scene::FigureKind;
  const toptrace::figures::SceneCaption& c = in.caption;
  bool ok = !c.caption.empty() && c.caption.size() <= toptrace::figures::kMaxCaptionLineBytes &&
            c.label.size() <= toptrace::figures::kMaxCaptionLabelBytes && !c.shows.empty() &&
            c.shows.size() <= toptrace::figures::kMaxCaptionShowsBytes;
  ok = ok && !in.variants.empty() && in.variants.size() <= 16;
  for (const toptrace::scene::Scene& v : in.variants) {
    const toptrace::physics::Model model = toptrace::physics::make_model(v.body, v.gravity);
    ok = ok && v.simulation.duration > 0 && v.initial.omega.allFinite() &&
         model.inertia_inv.allFinite();
  }
  const toptrace::scene::FigureDef& def = in.def();
  if (toptrace::scene::figure_kind_spec(def.kind).texts_are_markup) {
    for (const std::string& t : def.labels) ok = ok && figure_text_drawable(t);
    for (const std::string& t : def.titles) ok = ok && figure_text_drawable(t);
    if (def.labels.empty() && (def.kind == FigureKind::Series || def.kind == FigureKind::Phase))
      for (const toptrace::scene::SceneVariant& v : def.variants)
        ok = ok && figure_text_drawable(v.values());
  }
  for (const std::string& t : def.titles) ok = ok && t.size() <= toptrace::kMaxMarkupTextBytes;
  if (!ok) __builtin_trap();  // accepted, but a drawer would refuse it or the physics fail
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    check_figure_input(toptrace::figures::parse_figure_input(text, "fuzz.toml", "fuzz.toml"));
  } catch (const toptrace::InputError& e) {
    if (std::string_view(e.what()).rfind("fuzz.toml", 0) != 0) __builtin_trap();
  }
  return 0;
}
