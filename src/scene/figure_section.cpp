// [figure]: what the paper's figure set (`toptrace figures`) makes of this scene, and the values
// its panels or curves vary ([figure.vary]: dotted scene keys, each a list, zipped).
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <memory>

#include "options/names.hpp"
#include "physics/observable_registry.hpp"
#include "scene/edit_distance.hpp"
#include "scene/scene_variant_impl.hpp"
#include "scene/sections.hpp"
#include "scene/value_readers.hpp"
#include "util/markup.hpp"

namespace toptrace::scene {
namespace {

constexpr std::size_t kMaxVariants = 16;
constexpr std::size_t kMaxSeriesPanels = 8;

std::vector<std::string_view> kind_names() {
  std::vector<std::string_view> names;
  for (const FigureKindSpec& k : figure_kind_specs()) names.push_back(k.name);
  return names;
}

// Refuses a key the kind does not take: one another kind takes is named as such (not a typo),
// anything else gets the did-you-mean of refuse_unknown_keys.
void refuse_keys_of_other_kinds(const TableReader& t, const FigureKindSpec& kind) {
  std::vector<std::string_view> known = {"name", "kind"};
  known.insert(known.end(), kind.keys.begin(), kind.keys.end());
  for (auto&& [key, value] : t.table()) {
    const std::string_view k = key.str();
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    std::vector<std::string_view> takers;
    for (const FigureKindSpec& other : figure_kind_specs())
      if (std::find(other.keys.begin(), other.keys.end(), k) != other.keys.end())
        takers.push_back(other.name);
    if (takers.empty()) continue;
    t.fail(k, "kind = \"" + std::string(kind.name) + "\" takes no key \"" + std::string(k) +
                  "\" (it is a key of kind " + options::quoted_list(takers) +
                  "); expected one of: " + options::quoted_list(known));
  }
  t.refuse_unknown_keys(known);
}

// An observable's name (physics/observable_registry.hpp), refused with the names it could be a
// misspelling of, or the whole list.
std::string observable_at(const TableReader& t, const toml::node& n, const std::string& path) {
  const std::optional<std::string_view> text = n.value<std::string_view>();
  if (!text) t.fail_node(n, path, "found " + describe_node(n) + ", expected an observable's name");
  if (physics::find_observable(*text)) return std::string(*text);
  std::vector<std::string_view> names;
  for (const physics::ObservableSpec& o : physics::observable_specs()) names.push_back(o.name);
  const std::vector<std::string_view> near = misspelt_key_candidates(*text, names);
  std::string message =
      "found \"" + std::string(*text) + "\", expected one of: " + physics::observable_names();
  if (!near.empty()) message += " (did you mean " + options::quoted_list(near) + "?)";
  t.fail_node(n, path, message);
}

// A list of 1 to `most` strings, `want` of them when given.
std::vector<std::string> string_list(const TableReader& t, std::string_view key, std::size_t most,
                                     std::optional<std::size_t> want, const std::string& what) {
  const toml::node* n = t.node(key);
  const toml::array* list = n->as_array();
  const bool ok = list && !list->empty() && list->size() <= most &&
                  list->is_homogeneous(toml::node_type::string) && (!want || list->size() == *want);
  if (!ok)
    t.fail(key, "found " + describe_node(*n) + ", expected " +
                    (want ? std::to_string(*want) : "1 to " + std::to_string(most)) + " strings, " +
                    what);
  std::vector<std::string> out;
  for (const toml::node& s : *list) out.emplace_back(*s.value<std::string_view>());
  return out;
}

// Each entry of `key` (read by string_list) as the drawer will take it: at most
// kMaxMarkupTextBytes, and valid plot markup when the kind draws it through the plot layer.
// Refused at the entry, file:line:column, with what to write instead.
void check_figure_texts(const TableReader& t, std::string_view key, bool markup) {
  const toml::array& list = *t.node(key)->as_array();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string_view text = *list[i].value<std::string_view>();
    const std::string path = t.key_path(key) + "[" + std::to_string(i) + "]";
    if (text.size() > kMaxMarkupTextBytes)
      t.fail_node(list[i], path,
                  "found a text of " + std::to_string(text.size()) + " bytes, expected at most " +
                      std::to_string(kMaxMarkupTextBytes) +
                      " (one line of the figure; say more in the caption's # Shows: lines)");
    if (markup)
      if (const std::optional<std::string> problem = markup_problem(text))
        t.fail_node(list[i], path,
                    "found text that is not plot markup: " + *problem +
                        "; expected x_{sub}, x^{sup}, \\it{…}, \\bf{…}, \\dot{…}, and \\_ \\^ "
                        "\\{ \\} \\\\ for those characters themselves");
  }
}

// The legend a curve gets without `labels`: its variant's values, as the drawer writes them.
void check_variant_legends(const TableReader& t, const std::vector<SceneVariant>& variants) {
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const std::string legend = variants[i].values();
    // The length first: the markup parser recurses once per group, so it sees bounded texts only.
    const std::optional<std::string> problem =
        legend.size() > kMaxMarkupTextBytes ? std::to_string(legend.size()) + " bytes, more than " +
                                                  std::to_string(kMaxMarkupTextBytes)
                                            : markup_problem(legend);
    if (problem)
      t.fail("vary", "curve " + std::to_string(i) + "'s legend would be its values, \"" +
                         legend.substr(0, 60) + "\", which the plot cannot draw (" + *problem +
                         "); expected labels = [...] naming each curve");
  }
}

std::vector<std::string> observables(const TableReader& t, std::string_view key) {
  const toml::node* n = t.node(key);
  const toml::array* list = n->as_array();
  if (!list || list->empty() || list->size() > kMaxSeriesPanels)
    t.fail(key, "found " + describe_node(*n) + ", expected a list of 1 to " +
                    std::to_string(kMaxSeriesPanels) +
                    " observables' names, one panel each, e.g. [\"theta\", \"phi_dot\"]");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < list->size(); ++i)
    out.push_back(observable_at(t, (*list)[i], t.key_path(key) + "[" + std::to_string(i) + "]"));
  return out;
}

std::string one_observable(const TableReader& t, std::string_view key, std::string_view example) {
  const toml::node* n = t.node(key);
  if (!n) t.fail_missing(key, "an observable's name, e.g. \"" + std::string(example) + "\"");
  return observable_at(t, *n, t.key_path(key));
}

// The figure set's own files: a figure may not take their stems as its name.
void refuse_set_file_stem(const TableReader& t, const std::string& name) {
  std::vector<std::string_view> clashes;
  for (const std::string_view file : kFigureSetFiles)
    if (file.substr(0, file.find('.')) == name) clashes.push_back(file);
  if (clashes.empty()) return;
  std::string own, all;
  for (const std::string_view c : clashes) own += (own.empty() ? "" : ", ") + std::string(c);
  for (const std::string_view f : kFigureSetFiles)
    all += (all.empty() ? "" : ", ") + std::string(f);
  t.fail("name", "found \"" + name + "\", the name of the figure set's own " + own +
                     " (the set writes " + all + "), expected another name");
}

// [figure] legend, in the order of FigureLegend.
constexpr std::array<std::string_view, 7> kFigureLegendNames = {
    "auto", "outside", "none", "upper left", "upper right", "lower left", "lower right"};

// A print length, "8.6 cm" (cm, mm, in, pt), in points; refused outside [lo_pt, hi_pt].
std::optional<double> print_length_pt(const TableReader& t, std::string_view key, double lo_pt,
                                      double hi_pt, std::string_view example) {
  const toml::node* n = t.node(key);
  if (!n) return std::nullopt;
  const std::string expected =
      "a length with its unit (cm, mm, in or pt), e.g. \"" + std::string(example) + "\"";
  const std::optional<std::string_view> text = n->value<std::string_view>();
  if (!text) t.fail(key, "found " + describe_node(*n) + ", expected " + expected);
  const std::string_view s = *text;
  const std::size_t unit_at = s.find_first_of("abcdefghijklmnopqrstuvwxyz");
  std::string_view number = s.substr(0, unit_at), unit;
  if (unit_at != std::string_view::npos) unit = s.substr(unit_at);
  while (!number.empty() && number.back() == ' ') number.remove_suffix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
  double per_unit = 0;
  if (unit == "cm") per_unit = 72 / 2.54;
  if (unit == "mm") per_unit = 72 / 25.4;
  if (unit == "in") per_unit = 72;
  if (unit == "pt") per_unit = 1;
  if (number.empty() || ec != std::errc() || end != number.data() + number.size() ||
      per_unit == 0 || !std::isfinite(value))
    t.fail(key, "found \"" + std::string(s.substr(0, 40)) + "\", expected " + expected);
  const double pt = value * per_unit;
  if (!(pt >= lo_pt && pt <= hi_pt))
    t.fail(key, "found \"" + std::string(s) + "\" (" + format_number(pt) + " pt), expected " +
                    format_number(lo_pt) + " pt to " + format_number(hi_pt) + " pt (" +
                    format_number(lo_pt / 72) + " in to " + format_number(hi_pt / 72) + " in)");
  return pt;
}

// A number in [lo, hi], plain (no unit).
std::optional<double> plain_number_in(const TableReader& t, std::string_view key, double lo,
                                      double hi, std::string_view what) {
  const toml::node* n = t.node(key);
  if (!n) return std::nullopt;
  const std::optional<double> v = n->is_number() ? n->value<double>() : std::nullopt;
  if (!v || !(*v >= lo && *v <= hi))
    t.fail(key, "found " + describe_node(*n) + ", expected " + std::string(what) + " from " +
                    format_number(lo) + " to " + format_number(hi));
  return v;
}

// One [lo, hi] of `list` (its entry `path`), in the plotted units; on a log axis lo > 0.
AxisLimits limits_at(const TableReader& t, const toml::node& n, const std::string& path, bool log) {
  const toml::array* pair = n.as_array();
  const bool numbers =
      pair && pair->size() == 2 && (*pair)[0].is_number() && (*pair)[1].is_number();
  if (!numbers)
    t.fail_node(n, path,
                "found " + describe_node(n) +
                    ", expected [lo, hi]: two numbers in the plotted units (deg, rad/s, s, J)");
  const AxisLimits l{*(*pair)[0].value<double>(), *(*pair)[1].value<double>()};
  if (!(std::isfinite(l.lo) && std::isfinite(l.hi) && l.lo < l.hi))
    t.fail_node(n, path,
                "found [" + format_number(l.lo) + ", " + format_number(l.hi) +
                    "], expected finite limits with lo < hi");
  if (log && !(l.lo > 0))
    t.fail_node(n, path,
                "found [" + format_number(l.lo) + ", " + format_number(l.hi) +
                    "] on a log axis, expected 0 < lo < hi (a log axis shows values > 0 only)");
  if (!(std::max(std::fabs(l.lo), std::fabs(l.hi)) <= 1e300))
    t.fail_node(n, path, "found a limit beyond ±1e300, expected limits of at most 1e300");
  return l;
}

// xlim / ylim: [lo, hi] for every panel, or one pair per panel; `log(i)`: panel i's axis is log.
std::vector<AxisLimits> axis_limits(const TableReader& t, std::string_view key, std::size_t panels,
                                    const std::vector<bool>& log) {
  const toml::node* n = t.node(key);
  if (!n) return {};
  const toml::array* list = n->as_array();
  const bool per_panel = list && !list->empty() && (*list)[0].is_array();
  const std::string path = t.key_path(key);
  if (!per_panel)
    return {limits_at(t, *n, path, std::find(log.begin(), log.end(), true) != log.end())};
  if (list->size() != panels)
    t.fail(key, "found " + std::to_string(list->size()) + " pairs, expected [lo, hi] for every " +
                    "panel, or " + std::to_string(panels) + (panels == 1 ? " pair" : " pairs") +
                    ", one per panel");
  std::vector<AxisLimits> out;
  for (std::size_t i = 0; i < list->size(); ++i)
    out.push_back(limits_at(t, (*list)[i], path + "[" + std::to_string(i) + "]", log[i]));
  return out;
}

bool plotted_on_log_axis(const std::string& observable) {
  return physics::observable(observable).kind == physics::ObservableKind::Dimensionless;
}

// The plot's keys of the 2D kinds: legend, xlim, ylim, width, dpi, font_size.
void read_plot_keys(const TableReader& t, const FigureKindSpec& spec, std::size_t panels,
                    FigureDef& f) {
  if (t.has("legend"))
    f.legend = static_cast<FigureLegend>(*optional_choice(t, "legend", kFigureLegendNames));
  std::vector<bool> x_log(panels, false), y_log(panels, false);
  for (std::size_t i = 0; i < panels; ++i) {
    if (spec.kind == FigureKind::Series) y_log[i] = plotted_on_log_axis(f.y[i]);
    if (spec.kind == FigureKind::Phase) {
      x_log[i] = plotted_on_log_axis(f.x);
      y_log[i] = plotted_on_log_axis(f.y[0]);
    }
  }
  f.xlim = axis_limits(t, "xlim", panels, x_log);
  f.ylim = axis_limits(t, "ylim", panels, y_log);
  f.width_pt = print_length_pt(t, "width", kMinFigureWidthPt, kMaxFigureWidthPt, "8.6 cm");
  f.font_pt = print_length_pt(t, "font_size", kMinFigureFontPt, kMaxFigureFontPt, "8 pt");
  f.dpi = plain_number_in(t, "dpi", kMinFigureDpi, kMaxFigureDpi, "pixels per inch");
  // The kind's own width where none is given (figures/: frequency 300 pt, or 180 pt a panel;
  // the others 430 pt): the PNG stays a picture a viewer opens.
  const double width = f.width_pt.value_or(spec.kind != FigureKind::Frequency ? 430.0
                                           : panels == 1                      ? 300.0
                                                                              : 180.0 * panels);
  if (f.dpi && width * *f.dpi / 72 > kMaxFigurePixels)
    t.fail("dpi", "found " + format_number(*f.dpi) + ", which makes the PNG " +
                      format_number(std::round(width * *f.dpi / 72)) +
                      " pixels wide; expected at most " + format_number(kMaxFigurePixels) +
                      " (a lower dpi, or a smaller width)");
}

std::vector<SceneVariant> read_vary(const TableReader& vary) {
  std::size_t count = 0;
  std::string first_key;
  for (auto&& [key, value] : vary.table()) {
    const std::string name(key.str());
    const toml::array* list = value.as_array();
    if (!list || list->empty() || list->size() > kMaxVariants)
      vary.fail(name, "found " + describe_node(value) + ", expected a list of 1 to " +
                          std::to_string(kMaxVariants) + " values for the scene key \"" + name +
                          "\", one per panel");
    if (count == 0) {
      count = list->size();
      first_key = name;
    } else if (list->size() != count) {
      vary.fail(name, "found " + std::to_string(list->size()) + " values, expected " +
                          std::to_string(count) + " like \"" + first_key +
                          "\" (the lists are zipped: one value of each per panel)");
    }
  }
  std::vector<SceneVariant::Impl> variants(count);
  for (auto&& [key, value] : vary.table()) {
    const toml::array& list = *value.as_array();
    for (std::size_t i = 0; i < count; ++i)
      variants[i].settings.push_back(
          make_setting(std::string(key.str()), list[i], vary.origin_of(list[i]).file,
                       vary.where(key.str()) + "[" + std::to_string(i) + "]"));
  }
  std::vector<SceneVariant> out;
  for (SceneVariant::Impl& v : variants)
    out.emplace_back(std::make_shared<const SceneVariant::Impl>(std::move(v)));
  return out;
}

}  // namespace

void read_figure(const TableReader& root, Scene& scene) {
  const std::optional<TableReader> t = root.optional_table("figure");
  if (!t) return;
  FigureDef f;
  f.name = t->optional_string("name").value_or("");
  const bool name_ok = !f.name.empty() && f.name.size() <= kMaxFigureName &&
                       std::all_of(f.name.begin(), f.name.end(), [](char c) {
                         return std::islower(static_cast<unsigned char>(c)) ||
                                std::isdigit(static_cast<unsigned char>(c)) || c == '-';
                       });
  if (!name_ok)
    t->has("name")
        ? t->fail("name", "found \"" +
                              (f.name.size() > 40 ? f.name.substr(0, 40) + "..." : f.name) + "\"" +
                              (f.name.size() > kMaxFigureName
                                   ? " (" + std::to_string(f.name.size()) + " characters)"
                                   : "") +
                              ", expected a file stem of 1 to " + std::to_string(kMaxFigureName) +
                              " characters a-z, 0-9 and '-', e.g. \"fig-awakened\"")
        : t->fail_missing("name", "the stem of the figure's files, e.g. \"fig-awakened\"");
  refuse_set_file_stem(*t, f.name);
  const std::vector<std::string_view> names = kind_names();
  if (!t->has("kind")) t->fail_missing("kind", "one of: " + options::quoted_list(names));
  const FigureKindSpec& spec = figure_kind_specs()[*optional_choice(*t, "kind", names)];
  f.kind = spec.kind;
  refuse_keys_of_other_kinds(*t, spec);
  if (t->has("at")) {
    f.at = t->optional_number("at", Quantity::Time);
    if (!(*f.at >= 0 && *f.at <= scene.simulation.duration))
      t->fail("at", "found " + format_number(*f.at) + " s, expected 0 <= at <= the duration (" +
                        format_number(scene.simulation.duration) + " s)");
  }
  if (auto columns = optional_integer_in(*t, "columns", 1, 8))
    f.columns = static_cast<int>(*columns);
  if (const std::optional<TableReader> vary = t->optional_table("vary"))
    f.variants = read_vary(*vary);
  const std::size_t curves = std::max<std::size_t>(1, f.variants.size());
  if (spec.kind == FigureKind::Series) {
    if (!t->has("y"))
      t->fail_missing("y", "a list of observables' names, one panel each, e.g. [\"theta\"]");
    f.y = observables(*t, "y");
  } else if (spec.kind == FigureKind::Phase) {
    f.x = one_observable(*t, "x", "theta");
    f.y = {one_observable(*t, "y", "theta_dot")};
  }
  if (t->has("labels")) {
    f.labels = string_list(*t, "labels", kMaxVariants, curves, "one label per curve (variant)");
    check_figure_texts(*t, "labels", spec.texts_are_markup);
  } else if (spec.texts_are_markup &&
             (spec.kind == FigureKind::Series || spec.kind == FigureKind::Phase)) {
    check_variant_legends(*t, f.variants);  // the curves' legends without labels
  }
  if (t->has("titles")) {
    const std::size_t panels = spec.panels == FigurePanels::PerVariant      ? curves
                               : spec.panels == FigurePanels::PerObservable ? f.y.size()
                                                                            : 1;
    f.titles = string_list(*t, "titles", panels, panels, "one title per panel");
    check_figure_texts(*t, "titles", spec.texts_are_markup);
  }
  if (spec.texts_are_markup || spec.kind == FigureKind::Potential) {  // the 2D kinds
    const std::size_t panels = spec.panels == FigurePanels::PerVariant      ? curves
                               : spec.panels == FigurePanels::PerObservable ? f.y.size()
                                                                            : 1;
    read_plot_keys(*t, spec, panels, f);
  }
  scene.figure = std::move(f);
}

}  // namespace toptrace::scene
