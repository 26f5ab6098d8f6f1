// The layers are one-way (DESIGN.md): each src/<layer> includes headers only from itself and the
// layers below it, its CMake target links only those, and the layers that must stay free of
// drawing code (options, physics, viz) include no GL, Cairo, PLplot or libav header.
#include <gtest/gtest.h>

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
      {"viz", {"util", "options", "physics", "plot"}},  // plot: the inset chart
      {"scene", {"util", "options", "physics"}},
      {"render", {"util", "options", "viz"}},
      {"media", {"util", "toptrace"}},
      {"plot", {"util"}},
      {"pipeline", {"util", "options", "physics", "viz", "scene", "render", "media"}},
      {"figures",
       {"util", "toptrace", "options", "physics", "viz", "scene", "render", "media", "plot",
        "pipeline"}},
      {"sweep", {"util", "options", "physics", "scene", "media", "pipeline"}},
      {"app",
       {"util", "toptrace", "options", "physics", "viz", "scene", "render", "media", "plot",
        "pipeline", "figures", "sweep"}},
  };
  return layers;
}

// Headers of libraries that draw, encode or parse files; the plain layers must not see them.
const std::vector<std::string> kDrawingHeaders = {
    "GL/",        "GLES",        "EGL/",      "KHR/",     "glad",        "epoxy",
    "osmesa",     "cairo",       "plplot",    "plstream", "libavcodec/", "libavformat/",
    "libavutil/", "libswscale/", "stb_image", "toml++"};
const std::set<std::string> kPlainLayers = {"options", "physics", "viz"};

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
        << e.path() << ": a new layer needs its place in this test and in DESIGN.md";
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
    for (const Include& inc : includes_of(kSrc / layer))
      for (const std::string& bad : kDrawingHeaders)
        EXPECT_EQ(inc.header.find(bad), std::string::npos)
            << inc.file << ":" << inc.line << ": " << layer << " includes " << inc.header;
}

TEST(Layering, CMakeTargetsLinkOnlyLayersBelow) {
  const std::regex ours(R"(toptrace_([a-z]+))");
  for (const auto& [layer, below] : allowed()) {
    const fs::path cmake = kSrc / layer / "CMakeLists.txt";
    if (!fs::exists(cmake)) continue;
    const std::string text = read(cmake);
    // Only what target_link_libraries(...) names counts.
    const std::regex link(R"(target_link_libraries\s*\(([^)]*)\))");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), link);
         it != std::sregex_iterator(); ++it) {
      const std::string args = (*it)[1];
      for (auto t = std::sregex_iterator(args.begin(), args.end(), ours);
           t != std::sregex_iterator(); ++t) {
        const std::string name = (*t)[1];
        if (name == "warnings" || !allowed().count(name)) continue;  // flags, executables
        EXPECT_TRUE(name == layer || below.count(name))
            << cmake << ": toptrace_" << layer << " links toptrace_" << name
            << ", which is not below it";
      }
    }
  }
}

}  // namespace
}  // namespace toptrace
