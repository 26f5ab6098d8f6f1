// [figure]: what the paper's figure set (`toptrace figures`) makes of this scene, and the values
// its panels or curves vary ([figure.vary]: dotted scene keys, each a list, zipped).
#include <algorithm>
#include <array>
#include <cctype>
#include <memory>

#include "options/names.hpp"
#include "scene/scene_variant_impl.hpp"
#include "scene/sections.hpp"
#include "scene/value_readers.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 6> kFigureKeys = {"name",    "kind",   "at",
                                                         "columns", "titles", "vary"};
constexpr std::array kFigureKinds = {FigureDef::Kind::BodyDiagram, FigureDef::Kind::TracePanels,
                                     FigureDef::Kind::Potential,   FigureDef::Kind::Frequency,
                                     FigureDef::Kind::Video,       FigureDef::Kind::Equivalence};
constexpr std::size_t kMaxVariants = 16;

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
  t->refuse_unknown_keys(kFigureKeys);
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
  if (!t->has("kind")) t->fail_missing("kind", "one of: " + options::quoted_list(kFigureKindNames));
  f.kind = kFigureKinds[*optional_choice(*t, "kind", kFigureKindNames)];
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
  if (const toml::node* n = t->node("titles")) {
    const toml::array* list = n->as_array();
    const std::size_t want = std::max<std::size_t>(1, f.variants.size());
    if (!list || list->size() != want || !list->is_homogeneous(toml::node_type::string))
      t->fail("titles", "found " + describe_node(*n) + ", expected " + std::to_string(want) +
                            " strings, one title per panel");
    for (const toml::node& title : *list) f.titles.emplace_back(*title.value<std::string_view>());
  }
  scene.figure = std::move(f);
}

}  // namespace toptrace::scene
