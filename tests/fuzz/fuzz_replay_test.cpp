// Every input the libFuzzer targets found that crashed, hung, leaked or tripped a sanitizer
// (tests/fuzz/<target>/crashes/, one ctest test each), and the minimised corpora
// (tests/fuzz/<target>/corpus/), replayed through the real code: each must be refused with an
// InputError that names the input, or load fine and satisfy what the fuzz target checks. Under
// the sanitizer build (scripts/test.sh) a leak or a report in any of them fails the suite too.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "figures/figure_input.hpp"
#include "media/mp4_segments.hpp"
#include "media/png.hpp"
#include "physics/body.hpp"
#include "plot_ticks_check.hpp"
#include "regression/hash_library.hpp"
#include "scene/figure_kinds.hpp"
#include "scene/figure_set_file.hpp"
#include "scene/scene.hpp"
#include "scene/sweep_file.hpp"
#include "sweep/job_result.hpp"
#include "util/error.hpp"
#include "util/markup.hpp"
#include "util/relative_path.hpp"

namespace toptrace::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = fs::path(TOPTRACE_SOURCE_DIR) / "tests" / "fuzz";

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// "" when a reader handles the input as it promises, else what went wrong: a refusal must name
// the input, an accepted input must keep the promises the fuzz target checks (fuzz/*_fuzz.cpp).
template <typename Read, typename Check>
std::string replay_reader(const fs::path& path, const std::string& name, Read read, Check check) {
  try {
    return check(read(bytes_of(path), name)) ? "" : "accepted an input that breaks its promises";
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.rfind(name, 0) == 0 ? "" : "refusal does not name the input: " + what;
  } catch (const std::exception& e) {
    return std::string("escaped as another exception: ") + e.what();
  }
}

std::string replay_scene(const fs::path& path) {
  return replay_reader(
      path, path.filename().string(),
      [](const std::string& text, const std::string& name) {
        return scene::parse_scene(text, name);
      },
      [](const scene::Scene& s) {  // the physics takes what the loader accepts
        const physics::Model model = physics::make_model(s.body, s.gravity);
        return s.simulation.duration > 0 && s.initial.omega.allFinite() &&
               model.inertia_inv.allFinite();
      });
}

std::string replay_png(const fs::path& path) {
  const std::string name = path.filename().string();
  try {
    const std::string bytes = bytes_of(path);
    const Image image = media::decode_png(
        std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), name);
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != 4 * static_cast<std::size_t>(image.width) * image.height)
      return "decoded an image whose size and pixels disagree";
    return "";
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.rfind(name + ": cannot read PNG", 0) == 0 ? "" : "unclear refusal: " + what;
  } catch (const std::exception& e) {
    return std::string("escaped as another exception: ") + e.what();
  }
}

std::string replay_library(const fs::path& path) {
  return replay_reader(
      path, "fuzz.json", regression::parse_hash_library, [](const regression::HashLibrary& l) {
        for (const auto& [id, e] : l.entries)
          for (const regression::Baseline& b : e.baselines)
            if (b.width <= 0 || b.sha256.size() != 64 || relative_path_problem(b.thumbnail) ||
                b.environment < 0 || b.environment >= static_cast<int>(l.environments.size()))
              return false;
        return true;
      });
}

std::string replay_result(const fs::path& path) {
  return replay_reader(path, "result.json", sweep::parse_result, [](const sweep::JobResult& r) {
    for (const std::string& out : r.outputs)
      if (relative_path_problem(out)) return false;
    return r.fingerprint.size() == 16;
  });
}

std::string replay_sweep(const fs::path& path) {
  const std::string file = (kRoot.parent_path() / "sweep" / "data" / "fuzz_sweep.toml").string();
  return replay_reader(
      path, file,
      [](const std::string& text, const std::string& name) {
        return scene::parse_sweep(text, name, 64);
      },
      [](const scene::Sweep& s) { return !s.jobs.empty() && s.jobs.size() <= 64; });
}

std::string replay_segment_tag(const fs::path& path) {
  const std::string text = bytes_of(path);
  const auto tag = media::parse_segment_tag(text);
  if (!tag) return "";
  return media::format_segment_tag(*tag) == text && tag->count <= std::size_t(tag->total_frames)
             ? ""
             : "accepted a tag toptrace does not write";
}

// The plot_ticks target's checks (plot_ticks_check.hpp): ranges and ticks of any doubles.
std::string replay_plot_ticks(const fs::path& path) {
  const std::string bytes = bytes_of(path);
  try {
    return plot_ticks_problem(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  } catch (const std::exception& e) {
    return std::string("escaped as another exception: ") + e.what();
  }
}

std::string replay_figures_toml(const fs::path& path) {
  return replay_reader(path, "figures.toml", scene::parse_figure_set_file,
                       [](const scene::FigureSetFile& f) {
                         std::vector<std::string> names;
                         for (const auto& e : f.order) names.push_back(e.name);
                         std::sort(names.begin(), names.end());
                         for (const auto* text : {&f.title, &f.source, &f.intro})
                           if (*text && ((*text)->empty() || (*text)->size() > 4000)) return false;
                         return std::adjacent_find(names.begin(), names.end()) == names.end();
                       });
}

bool replayed_text_drawable(const std::string& text) {
  return text.size() <= kMaxMarkupTextBytes && !markup_problem(text);
}

std::string replay_figure_scene(const fs::path& path) {
  return replay_reader(
      path, "fuzz.toml",
      [](const std::string& text, const std::string& name) {
        return figures::parse_figure_input(text, name, name);
      },
      [](const figures::FigureInput& in) {  // what fuzz/figure_scene_fuzz.cpp checks
        if (in.variants.empty() || in.variants.size() > 16 || in.caption.caption.empty() ||
            in.caption.shows.empty())
          return false;
        const scene::FigureDef& def = in.def();
        if (!scene::figure_kind_spec(def.kind).texts_are_markup) return true;
        for (const auto* list : {&def.labels, &def.titles})
          for (const std::string& t : *list)
            if (!replayed_text_drawable(t)) return false;
        if (def.labels.empty())
          for (const scene::SceneVariant& v : def.variants)
            if ((def.kind == scene::FigureKind::Series || def.kind == scene::FigureKind::Phase) &&
                !replayed_text_drawable(v.values()))
              return false;
        return true;
      });
}

std::string replay(const fs::path& path) {
  const std::string target = path.parent_path().parent_path().filename().string();
  if (target == "png") return replay_png(path);
  if (target == "library") return replay_library(path);
  if (target == "result") return replay_result(path);
  if (target == "sweep") return replay_sweep(path);
  if (target == "segment_tag") return replay_segment_tag(path);
  if (target == "plot_ticks") return replay_plot_ticks(path);
  if (target == "figures_toml") return replay_figures_toml(path);
  if (target == "figure_scene") return replay_figure_scene(path);
  return replay_scene(path);
}

const char* const kTargets[] = {"scene",       "png",        "library",      "result",      "sweep",
                                "segment_tag", "plot_ticks", "figures_toml", "figure_scene"};

// One test per input that ever crashed, named by its file.
class FuzzCrash : public ::testing::TestWithParam<fs::path> {};

TEST_P(FuzzCrash, IsHandledCleanly) {
  EXPECT_EQ(replay(GetParam()), "") << GetParam();
}

std::vector<fs::path> crash_inputs() {
  std::vector<fs::path> all;
  for (const char* target : kTargets)
    for (const fs::path& p : files_in(kRoot / target / "crashes")) all.push_back(p);
  return all;
}

std::string test_name(const ::testing::TestParamInfo<fs::path>& info) {
  std::string name = info.param.parent_path().parent_path().filename().string() + "_" +
                     info.param.filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Found, FuzzCrash, ::testing::ValuesIn(crash_inputs()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(FuzzCrash);

// The corpora: many inputs each, one test per target. The input being replayed is printed
// first, so a crash names it in the test's output.
void replay_corpus(const std::string& target, std::size_t at_least) {
  const std::vector<fs::path> inputs = files_in(kRoot / target / "corpus");
  EXPECT_GE(inputs.size(), at_least) << "the committed corpus of " << target << " is missing";
  for (const fs::path& path : inputs) {
    std::cerr << "replaying " << path.filename().string() << "\n";
    const std::string problem = replay(path);
    EXPECT_EQ(problem, "") << path;
  }
  std::cerr << inputs.size() << " inputs replayed\n";
}

TEST(FuzzCorpus, SceneInputsAreLoadedOrRefusedCleanly) {
  replay_corpus("scene", 100);
}

TEST(FuzzCorpus, PngInputsAreDecodedOrRefusedCleanly) {
  replay_corpus("png", 50);
}

TEST(FuzzCorpus, HashLibraryInputsAreReadOrRefusedCleanly) {
  replay_corpus("library", 20);
}

TEST(FuzzCorpus, ResultJsonInputsAreReadOrRefusedCleanly) {
  replay_corpus("result", 20);
}

TEST(FuzzCorpus, SweepFileInputsAreReadOrRefusedCleanly) {
  replay_corpus("sweep", 20);
}

TEST(FuzzCorpus, SegmentTagInputsAreReadOrRefusedCleanly) {
  replay_corpus("segment_tag", 10);
}

// Constant, ulp-wide (1.0, 1e300, 5e-324), huge (±1e308, DBL_MAX), denormal data, explicit
// limits an ulp apart, tick steps 1e-300 of the range, log axes: each ends with a few ticks.
TEST(FuzzCorpus, PlotTicksInputsKeepTheirPromises) {
  replay_corpus("plot_ticks", 17);
}

// The replay's two good outcomes: a shipped scene loads; a syntax error is refused by name.
TEST(FuzzCorpus, ReplayAcceptsALoadedSceneAndANamedRefusal) {
  EXPECT_EQ(replay_scene(fs::path(TOPTRACE_SOURCE_DIR) / "scenes" / "sleeping.toml"), "");
  const fs::path temp = fs::temp_directory_path() / "toptrace_fuzz_replay_bad.toml";
  std::ofstream(temp) << "[body\n";
  EXPECT_EQ(replay_scene(temp), "");  // refused with file:line:column: fine
  fs::remove(temp);
}

TEST(FuzzCorpus, FiguresTomlInputsAreReadOrRefusedCleanly) {
  replay_corpus("figures_toml", 10);
}

TEST(FuzzCorpus, FigureSceneInputsAreReadOrRefusedCleanly) {
  replay_corpus("figure_scene", 10);
}

}  // namespace
}  // namespace toptrace::fuzz
