#pragma once
// What each figure kind draws and records: its drawer, one entry per scene::FigureKind in one
// table (figure_kinds.cpp, checked against the enum at compile time). The scene layer's half of
// a kind — its name, keys and what it needs of its variants — is scene/figure_kinds.hpp. How to
// add a kind: docs/figure-kinds.md.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "figures/figure_input.hpp"
#include "figures/figure_record.hpp"
#include "util/image.hpp"

namespace toptrace::figures {

// Where the page shows a kind: among the figures (a picture with its caption), after them as
// data (a heading of its own, no picture), or with the videos at the end.
enum class PageRole { Picture, Data, Video };

struct FigureMakeContext {
  bool quiet = false;        // no progress on stderr
  bool interrupted = false;  // set by a kind that SIGINT/SIGTERM stopped midway
};

struct FigureKindDrawer {
  scene::FigureKind kind;
  // Writes the figure's files into `dir` and returns what it made.
  FigureRecord (*make)(const FigureInput& in, const std::filesystem::path& dir,
                       FigureMakeContext& context);
  // The names of the files make() writes (its record's `files`, in that order), known before
  // anything is drawn: the figure set plans its folder with them (make_figure_set refuses a set
  // whose drawer wrote others).
  std::vector<std::string> (*files)(const FigureInput& in);
  // The figure as one picture `width_px` wide, for the golden library; nullptr: not a picture.
  std::optional<Image> (*picture)(const FigureInput& in, int width_px);
  PageRole role;
  std::string_view heading;  // a Data kind's heading on the page
};

const FigureKindDrawer& figure_kind_drawer(scene::FigureKind kind);

}  // namespace toptrace::figures
