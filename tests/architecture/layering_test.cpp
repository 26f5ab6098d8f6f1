// The layers are one-way (docs/style.md, "Layers"): each src/<layer> includes headers only from
// itself and the layers below it, its CMake target links only those, and the layers that must stay
// free of drawing code (options, physics, viz) neither include nor link a GL, Cairo, PLplot or
// libav library or a layer that rasterises (plot, render, media); viz hands the renderer no pixels.
// The `toptrace` executable itself (toptrace_app_core and main.cpp) draws nothing either: the
// drawing commands' work is in toptrace-draw.so (app/commands.hpp, app/command_spec.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace toptrace {
namespace {

namespace fs = std::filesystem;

// What each layer may use, besides itself. "toptrace/" is util's generated version header.
const std::map<std::string, std::set<std::string>>& allowed() {
  static const std::map<std::string, std::set<std::string>> layers = {
      {"util", {"toptrace"}},
      {"options", {"util"}},
      {"physics", {"util"}},
      {"viz", {"util", "options", "physics"}},
      {"scene", {"util", "options", "physics"}},
      {"render", {"util", "options", "viz", "plot"}},  // plot: the frames' strip charts
      {"media", {"util", "toptrace"}},
      // Hashes, hash libraries, folder checks and their reports: above the files they read
      // (media) and the GL whose environment they record (render).
      {"regression", {"util", "toptrace", "options", "render", "media"}},
      {"gltf", {"util", "toptrace", "options", "physics", "viz"}},  // no render: GL-free
      {"plot", {"util"}},
      {"pipeline", {"util", "options", "physics", "viz", "scene", "render", "media", "gltf"}},
      {"figures",
       {"util", "toptrace", "options", "physics", "viz", "scene", "render", "media", "plot", "gltf",
        "pipeline"}},
      {"sweep", {"util", "options", "physics", "scene", "media", "pipeline"}},
      {"app",
       {"util", "toptrace", "options", "physics", "viz", "scene", "render", "media", "regression",
        "plot", "gltf", "pipeline", "figures", "sweep"}},
  };
  return layers;
}

// Headers of libraries that draw, encode or parse files; the plain layers must not see them.
const std::vector<std::string> kDrawingHeaders = {
    "GL/",        "GLES",        "EGL/",      "KHR/",     "glad",        "epoxy",
    "osmesa",     "cairo",       "plplot",    "plstream", "libavcodec/", "libavformat/",
    "libavutil/", "libswscale/", "stb_image", "toml++",   "tiny_gltf"};
const std::set<std::string> kPlainLayers = {"options", "physics", "viz"};
// The layers that make pixels or files; a plain layer uses none of them, whatever allowed() says.
const std::set<std::string> kDrawingLayers = {"plot", "render", "media", "regression"};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Include {
  fs::path file;
  int line = 0;
  std::string header;
  bool quoted = false;
};

std::vector<Include> includes_of(const fs::path& layer_dir) {
  std::vector<Include> out;
  const std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  for (const auto& e : fs::recursive_directory_iterator(layer_dir)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".hpp" && ext != ".cpp" && ext != ".in") continue;
    std::istringstream text(read(e.path()));
    std::string line;
    for (int n = 1; std::getline(text, line); ++n) {
      std::smatch m;
      if (std::regex_search(line, m, include)) out.push_back({e.path(), n, m[2], m[1] == "\""});
    }
  }
  return out;
}

const fs::path kSrc = fs::path(TOPTRACE_SOURCE_DIR) / "src";

TEST(Layering, EveryLayerFolderIsKnown) {
  for (const auto& e : fs::directory_iterator(kSrc)) {
    if (!e.is_directory()) continue;
    EXPECT_TRUE(allowed().count(e.path().filename().string()))
        << e.path() << ": a new layer needs its place in this test and in docs/style.md";
  }
}

TEST(Layering, LayersIncludeOnlyThemselvesAndLayersBelow) {
  int checked = 0;
  for (const auto& [layer, below] : allowed()) {
    if (!fs::is_directory(kSrc / layer)) continue;
    for (const Include& inc : includes_of(kSrc / layer)) {
      if (!inc.quoted) continue;
      const std::string top = inc.header.substr(0, inc.header.find('/'));
      if (!allowed().count(top) && top != "toptrace") continue;  // not one of ours
      ++checked;
      EXPECT_TRUE(top == layer || below.count(top))
          << inc.file << ":" << inc.line << ": " << layer << " includes \"" << inc.header
          << "\" from the layer " << top << ", which is not below it";
    }
  }
  EXPECT_GT(checked, 100);  // the scan saw the sources
}

TEST(Layering, PlainLayersIncludeNoDrawingOrFileFormatLibrary) {
  for (const std::string& layer : kPlainLayers)
    for (const Include& inc : includes_of(kSrc / layer)) {
      for (const std::string& bad : kDrawingHeaders)
        EXPECT_EQ(inc.header.find(bad), std::string::npos)
            << inc.file << ":" << inc.line << ": " << layer << " includes " << inc.header;
      EXPECT_FALSE(kDrawingLayers.count(inc.header.substr(0, inc.header.find('/'))))
          << inc.file << ":" << inc.line << ": " << layer << " includes " << inc.header
          << " from a layer that draws: describe it in the frame and let render draw it";
    }
}

// The link lines of a CMake file: the words of every target_link_libraries(...).
std::vector<std::string> linked_names(const std::string& cmake) {
  std::vector<std::string> names;
  const std::regex link(R"(target_link_libraries\s*\(([^)]*)\))");
  const std::regex word(R"([A-Za-z0-9_:.${}-]+)");
  for (auto it = std::sregex_iterator(cmake.begin(), cmake.end(), link);
       it != std::sregex_iterator(); ++it) {
    const std::string args = (*it)[1];
    for (auto w = std::sregex_iterator(args.begin(), args.end(), word); w != std::sregex_iterator();
         ++w)
      names.push_back(w->str());
  }
  return names;
}

TEST(Layering, PlainLayersLinkNothingThatDraws) {
  int checked = 0;
  for (const std::string& layer : kPlainLayers) {
    const fs::path cmake = kSrc / layer / "CMakeLists.txt";
    ASSERT_TRUE(fs::exists(cmake)) << cmake;
    for (const std::string& name : linked_names(read(cmake))) {
      ++checked;
      // Every drawing or file-format library comes through pkg-config here (OSMesa, EGL, Cairo,
      // PLplot, libav, libdeflate); the layers that draw are toptrace_plot, _render, _media and
      // _regression.
      EXPECT_FALSE(name.starts_with("PkgConfig::")) << cmake << ": " << layer << " links " << name;
      EXPECT_FALSE(name.starts_with("toptrace_") && kDrawingLayers.count(name.substr(9)))
          << cmake << ": " << layer << " links " << name << ", a layer that draws";
    }
  }
  EXPECT_GT(checked, 10);  // the link lines were found
}

// viz reads physics' states (Eigen) in its .cpp files only: its headers, which render and the
// layers above include, forward-declare physics' types.
TEST(Layering, VizHeadersSeeNoEigen) {
  int checked = 0;
  for (const Include& inc : includes_of(kSrc / "viz")) {
    if (inc.file.extension() != ".hpp") continue;
    ++checked;
    EXPECT_TRUE(!inc.header.starts_with("Eigen") && !inc.header.starts_with("physics/"))
        << inc.file << ":" << inc.line << ": a viz header includes " << inc.header
        << "; forward-declare the physics type and include it in the .cpp";
  }
  EXPECT_GT(checked, 10);
}

// MuJoCo's split: the frame description is data (meshes, lines, texts, charts), never pixels. The
// RGBA container is util/image.hpp; no viz file sees it.
TEST(Layering, TheFrameDescriptionHoldsNoPixels) {
  int checked = 0;
  for (const Include& inc : includes_of(kSrc / "viz")) {
    ++checked;
    EXPECT_NE(inc.header, "util/image.hpp")
        << inc.file << ":" << inc.line
        << ": viz includes the image type; a frame describes what to draw, render draws it";
  }
  EXPECT_GT(checked, 20);
}

TEST(Layering, CMakeTargetsLinkOnlyLayersBelow) {
  for (const auto& [layer, below] : allowed()) {
    const fs::path cmake = kSrc / layer / "CMakeLists.txt";
    if (!fs::exists(cmake)) continue;
    // Only what target_link_libraries(...) names counts.
    for (const std::string& linked : linked_names(read(cmake))) {
      if (!linked.starts_with("toptrace_")) continue;
      const std::string name = linked.substr(9, linked.find('_', 9) - 9);  // figures_text: figures
      if (name == "warnings" || !allowed().count(name)) continue;          // flags, executables
      EXPECT_TRUE(name == layer || below.count(name))
          << cmake << ": toptrace_" << layer << " links toptrace_" << name
          << ", which is not below it";
    }
  }
}

// The sources of a target in a CMake file: the words of add_library(NAME ...) / add_executable.
std::vector<std::string> sources_of(const std::string& cmake, const std::string& target) {
  const std::regex def(R"((add_library|add_executable)\s*\()" + target + R"(\s+([^)]*)\))");
  std::smatch m;
  std::vector<std::string> out;
  if (!std::regex_search(cmake, m, def)) return out;
  std::istringstream words(m[2].str());
  for (std::string w; words >> w;)
    if (w.ends_with(".cpp")) out.push_back(w);
  return out;
}

// What the executable may include, besides app headers: the layers that draw nothing, and the
// figures' files of toptrace_figures_text (Table 1's text; a figure scene, and a whole set's
// inputs, read and validated).
bool core_may_include(const std::string& header) {
  const std::string top = header.substr(0, header.find('/'));
  return top == "app" || top == "util" || top == "toptrace" || top == "options" ||
         top == "physics" || top == "scene" || header == "figures/table1_text.hpp" ||
         header == "figures/figure_input.hpp" || header == "figures/scene_caption.hpp" ||
         header == "figures/figure_set_input.hpp";
}

TEST(Layering, TheExecutableIncludesNothingThatDraws) {
  const std::string cmake = read(kSrc / "app" / "CMakeLists.txt");
  std::vector<std::string> files = sources_of(cmake, "toptrace_app_core");
  ASSERT_GT(files.size(), 5u) << "toptrace_app_core's sources not found in src/app/CMakeLists.txt";
  for (const std::string& f : sources_of(cmake, "toptrace")) files.push_back(f);
  ASSERT_NE(std::find(files.begin(), files.end(), "main.cpp"), files.end());
  // Every file they include, followed through our headers in any layer.
  std::set<fs::path> seen;
  std::vector<fs::path> todo;
  for (const std::string& f : files) todo.push_back(kSrc / "app" / f);
  const std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  while (!todo.empty()) {
    const fs::path file = todo.back();
    todo.pop_back();
    if (!seen.insert(file).second) continue;
    std::istringstream text(read(file));
    std::string line;
    for (int n = 1; std::getline(text, line); ++n) {
      std::smatch m;
      if (!std::regex_search(line, m, include)) continue;
      const std::string header = m[2];
      for (const std::string& bad : kDrawingHeaders)
        EXPECT_EQ(header.find(bad), std::string::npos) << file << ":" << n << ": " << header;
      if (m[1] != "\"" || !fs::exists(kSrc / header)) continue;  // not one of ours
      EXPECT_TRUE(core_may_include(header))
          << file << ":" << n << ": the toptrace executable includes " << header
          << ", a layer that draws: move the work into toptrace-draw.so (command_spec.hpp: RunsIn)";
      todo.push_back(kSrc / header);
    }
  }
  EXPECT_GT(seen.size(), 20u);  // the walk reached the layers' headers
}

TEST(Layering, TheExecutableLinksNothingThatDraws) {
  const std::string cmake = read(kSrc / "app" / "CMakeLists.txt");
  const std::set<std::string> allowed_links = {
      "toptrace_app_core", "toptrace_scene", "toptrace_figures_text", "toptrace_physics",
      "toptrace_options",  "toptrace_util",  "toptrace_warnings"};
  int checked = 0;
  for (const std::string target : {"toptrace_app_core", "toptrace"}) {
    const std::regex link(R"(target_link_libraries\s*\()" + target + R"(\s+([^)]*)\))");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(cmake, m, link)) << target;
    const std::string args = m[1];
    const std::regex word(R"([A-Za-z0-9_:.${}-]+)");
    for (auto w = std::sregex_iterator(args.begin(), args.end(), word); w != std::sregex_iterator();
         ++w) {
      const std::string name = w->str();
      if (name == "PUBLIC" || name == "PRIVATE" || name == "INTERFACE") continue;
      ++checked;
      if (name.starts_with("toptrace_"))
        EXPECT_TRUE(allowed_links.count(name)) << target << " links " << name << ", which draws";
      else  // outside libraries: only these, none of which draws
        EXPECT_TRUE(name == "CLI11::CLI11" || name == "fmt::fmt" ||
                    name == "nlohmann_json::nlohmann_json" || name == "${CMAKE_DL_LIBS}")
            << target << " links " << name;
    }
  }
  EXPECT_GT(checked, 8);
}

}  // namespace
}  // namespace toptrace
