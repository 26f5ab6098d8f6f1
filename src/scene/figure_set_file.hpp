#pragma once
// figures.toml: what a folder of figure scenes says about itself — the page's title, the source
// its figures reproduce (a citation), a paragraph introducing them, whether Table 1 of the
// Lagrange-top paper belongs to the set, and the order of the figures on the page. Optional:
// without it the page says the figures are the folder's own.
//
//   title = "Nutation of heavy tops"
//   source = "H. Goldstein, Classical Mechanics, 3rd ed., § 5.7"
//   intro = "A heavy symmetric top started at rest ..."
//   table1 = false
//   order = ["fig-theta", "table1", "fig-phase"]   # figure names, and "table1"
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace toptrace::scene {

inline constexpr std::string_view kFigureSetFileName = "figures.toml";

struct FigureSetFile {
  std::filesystem::path path;  // empty: the folder has none
  std::optional<std::string> title, source, intro;
  bool table1 = false;
  struct Entry {
    std::string name;   // a figure's name, or "table1"
    std::string where;  // "file:line:column: order[2]", for refusals made against the set
  };
  std::vector<Entry> order;
};

// Reads `dir`/figures.toml, or returns an empty FigureSetFile when there is none (no entry of
// that name at all). InputError (file:line:column: key) for a syntax error, an unknown key or a
// value of the wrong type; "FILE: cannot read the figure set file (REASON)" when it is there but
// not a regular file one can read (a folder, a FIFO, a link to a device or to nothing) or larger
// than kMaxTextInputBytes (util/input_file.hpp).
FigureSetFile load_figure_set_file(const std::filesystem::path& dir);
// Reads `file` (a figures.toml), which must be there: what `toptrace check FILE` reads.
FigureSetFile read_figure_set_file(const std::filesystem::path& file);
// The same for text in memory; `source_name` stands for the file in messages.
FigureSetFile parse_figure_set_file(std::string_view text, std::string_view source_name);

}  // namespace toptrace::scene
