// libFuzzer target: figures.toml (scene::parse_figure_set_file) on arbitrary bytes, as `figures`
// and `check` read one. The one expected failure is InputError naming the file; a file that is
// read keeps the reader's promises: each text 1 to 4000 bytes, each name in `order` once (checked
// here independently, by sorting), each entry's place "figures.toml:LINE:COLUMN: order[i]".
// Build and run: scripts/fuzz.sh figures_toml SECONDS (docs/robustness.md).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "scene/figure_set_file.hpp"
#include "util/error.hpp"

namespace {

bool figures_toml_text_ok(const std::optional<std::string>& s) {
  return !s || (!s->empty() && s->size() <= 4000);
}

void check_figure_set_file(const toptrace::scene::FigureSetFile& f) {
  bool ok = figures_toml_text_ok(f.title) && figures_toml_text_ok(f.source) &&
            figures_toml_text_ok(f.intro);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < f.order.size(); ++i) {
    names.push_back(f.order[i].name);
    const std::string& where = f.order[i].where;
    const std::string tail = ": order[" + std::to_string(i) + "]";
    ok = ok && where.rfind("figures.toml:", 0) == 0 && where.size() > tail.size() &&
         where.compare(where.size() - tail.size(), tail.size(), tail) == 0;
  }
  std::sort(names.begin(), names.end());
  ok = ok && std::adjacent_find(names.begin(), names.end()) == names.end();
  if (!ok) __builtin_trap();  // read, but not what the reader promises
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    check_figure_set_file(toptrace::scene::parse_figure_set_file(text, "figures.toml"));
  } catch (const toptrace::InputError& e) {
    if (std::string_view(e.what()).rfind("figures.toml", 0) != 0) __builtin_trap();
  }
  return 0;
}
