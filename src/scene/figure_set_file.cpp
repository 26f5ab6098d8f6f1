#include "scene/figure_set_file.hpp"

#include <array>
#include <string_view>
#include <unordered_set>

#include "scene/toml_reader.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 5> kFigureSetKeys = {"title", "source", "intro", "table1",
                                                            "order"};
constexpr std::size_t kMaxTextBytes = 4000;  // a paragraph, not a chapter

std::optional<std::string> text_key(const TableReader& t, std::string_view key) {
  std::optional<std::string> s = t.optional_string(key);
  if (s && (s->empty() || s->size() > kMaxTextBytes))
    t.fail(key, "found a string of " + std::to_string(s->size()) + " bytes, expected 1 to " +
                    std::to_string(kMaxTextBytes));
  return s;
}

}  // namespace

FigureSetFile parse_figure_set_file(std::string_view text, std::string_view source_name) {
  const toml::table document = parse_toml(text, source_name);
  const TableReader root(document, "", std::string(source_name));
  root.refuse_unknown_keys(kFigureSetKeys);
  FigureSetFile f;
  f.path = std::filesystem::path(source_name);
  f.title = text_key(root, "title");
  f.source = text_key(root, "source");
  f.intro = text_key(root, "intro");
  f.table1 = root.optional_bool("table1").value_or(false);
  if (const toml::node* n = root.node("order")) {
    const toml::array* list = n->as_array();
    if (!list || !list->is_homogeneous(toml::node_type::string))
      root.fail("order", "found " + describe_node(*n) +
                             ", expected a list of figure names (and \"table1\") in page order");
    // A hash set of views into the document: linear in the names (the list may be long).
    std::unordered_set<std::string_view> seen;
    seen.reserve(list->size());
    f.order.reserve(list->size());
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string path = "order[" + std::to_string(i) + "]";
      const std::string_view name = *(*list)[i].value<std::string_view>();
      if (!seen.insert(name).second)
        root.fail_node((*list)[i], path,
                       "found \"" + std::string(name) +
                           "\" a second time, expected each "
                           "figure once");
      f.order.push_back(
          {std::string(name), location(source_name, root.origin_of((*list)[i]).begin, path)});
    }
  }
  return f;
}

FigureSetFile read_figure_set_file(const std::filesystem::path& file) {
  return parse_figure_set_file(read_input_file(file, kMaxTextInputBytes, "figure set file"),
                               file.string());
}

FigureSetFile load_figure_set_file(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / kFigureSetFileName;
  std::error_code ec;  // absent: no entry at all (a dangling link is one, and refused)
  if (std::filesystem::symlink_status(file, ec).type() == std::filesystem::file_type::not_found)
    return {};
  return read_figure_set_file(file);
}

}  // namespace toptrace::scene
