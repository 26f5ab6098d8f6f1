#include "scene/figure_set_file.hpp"

#include <array>
#include <fstream>
#include <sstream>

#include "scene/toml_reader.hpp"
#include "util/error.hpp"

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
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string path = "order[" + std::to_string(i) + "]";
      const std::string name(*(*list)[i].value<std::string_view>());
      for (const FigureSetFile::Entry& e : f.order)
        if (e.name == name)
          root.fail_node((*list)[i], path,
                         "found \"" + name +
                             "\" a second time, expected each "
                             "figure once");
      f.order.push_back({name, location(source_name, root.origin_of((*list)[i]).begin, path)});
    }
  }
  return f;
}

FigureSetFile load_figure_set_file(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / kFigureSetFileName;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return {};
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the figure set file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file.string() + ": cannot read the figure set file");
  return parse_figure_set_file(text.str(), file.string());
}

}  // namespace toptrace::scene
