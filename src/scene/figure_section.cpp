// [figure]: what the paper's figure set (`toptrace figures`) makes of this scene, and the values
// its panels or curves vary ([figure.vary]: dotted scene keys, each a list, zipped).
#include <algorithm>
#include <array>
#include <cctype>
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
  scene.figure = std::move(f);
}

}  // namespace toptrace::scene
