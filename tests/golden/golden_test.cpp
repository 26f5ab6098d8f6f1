// Every guarded picture rendered afresh and compared with tests/golden/golden.json: perceptual
// check always, exact SHA-256 where the environment matches the recorded one. One test per
// entry; failures leave pictures and an HTML summary in <build>/golden-failures/.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cctype>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include "failure_report.hpp"
#include "golden_check.hpp"
#include "golden_entries.hpp"
#include "golden_library.hpp"
#include "golden_reconcile.hpp"
#include "golden_render.hpp"
#include "media/png.hpp"

namespace toptrace::golden {
namespace {

const std::filesystem::path kSource = TOPTRACE_SOURCE_DIR;
const std::filesystem::path kGoldenDir = kSource / "tests/golden";
const std::filesystem::path kLibraryFile = kGoldenDir / "golden.json";
struct Cases {
  std::vector<Case> cases;
  std::string library_error;
};

const Cases& all_cases() {
  static const Cases cached = [] {
    Cases c;
    Library library;
    try {
      library = read_library(kLibraryFile);
    } catch (const std::exception& e) {
      c.library_error = e.what();
    }
    c.cases = reconcile(library, all_entries(kSource));
    return c;
  }();
  return cached;
}

std::string test_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name;
  for (const char ch : info.param.id)
    name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return name;
}

std::optional<Image> baseline_thumbnail(const Entry& baseline) {
  const std::filesystem::path file = kGoldenDir / baseline.thumbnail;
  if (!std::filesystem::exists(file)) return std::nullopt;
  return media::read_png(file);
}

class GoldenImage : public ::testing::TestWithParam<Case> {
 protected:
  const FailureReport report_{TOPTRACE_GOLDEN_FAILURES};

  void SetUp() override {
    std::vector<std::string> ids;
    for (const Case& c : all_cases().cases) ids.push_back(c.id);
    report_.keep_only(ids);
  }

  void fail(const Case& c, const std::string& message, std::optional<Image> result,
            std::optional<Image> thumb) {
    Failure f;
    f.id = c.id;
    f.scene = c.spec ? c.spec->scene : (c.baseline ? c.baseline->scene : "");
    f.message = message;
    f.result = std::move(result);
    f.baseline_thumbnail = std::move(thumb);
    f.diff_threshold = golden_tolerance().thumbnail_threshold;
    const std::filesystem::path index = report_.add(f);
    ADD_FAILURE() << c.id << ": " << message << "\n  pictures and summary: " << index.string();
  }
};

TEST_P(GoldenImage, LooksAsRecorded) {
  const Case& c = GetParam();
  ASSERT_TRUE(all_cases().library_error.empty())
      << all_cases().library_error << "; " << kUpdateHint;
  if (const std::string problem = bookkeeping_problem(c, kSource, kGoldenDir); !problem.empty()) {
    // Show what there is: the stale baseline, or the picture that has no entry yet.
    std::optional<Image> result;
    if (c.spec && c.spec->error.empty()) {
      SceneFrames frames(scene::load_scene(kSource / c.spec->scene));
      result = GoldenRenderer(frames.scene()).render(frames.frame_of(*c.spec));
    }
    fail(c, problem, std::move(result),
         c.baseline ? baseline_thumbnail(*c.baseline) : std::nullopt);
    return;
  }
  const EntrySpec& spec = *c.spec;
  const Entry& baseline = *c.baseline;
  SceneFrames frames(scene::load_scene(kSource / spec.scene));
  GoldenRenderer renderer(frames.scene());
  const Image result = renderer.render(frames.frame_of(spec));
  const Image thumb = media::read_png(kGoldenDir / baseline.thumbnail);

  Library library = read_library(kLibraryFile);
  const bool same_environment = renderer.environment() == library.environment;
  const EntryCheck check = check_entry(baseline, thumb, result, same_environment);
  std::cout << c.id << ": " << check.message << "\n";
  if (!same_environment)
    std::cout << "  environment: " << describe(renderer.environment()) << "; recorded with "
              << describe(library.environment) << ", so the exact hash is not required\n";
  if (check.pass) {
    report_.clear(c.id);
    return;
  }
  fail(c,
       check.message + (check.perceptual.pass ? "" : std::string(". If intended: ") + kUpdateHint),
       result, thumb);
}

INSTANTIATE_TEST_SUITE_P(Library, GoldenImage, ::testing::ValuesIn(all_cases().cases), test_name);

TEST(GoldenLibrary, RecordsItsEnvironmentAndEveryThumbnail) {
  const Library library = read_library(kLibraryFile);
  EXPECT_FALSE(library.environment.gl_renderer.empty());
  EXPECT_FALSE(library.environment.cpu_vendor.empty());
  EXPECT_FALSE(library.images.empty());
  std::set<std::string> named;
  for (const auto& [id, entry] : library.images) {
    EXPECT_EQ(entry.thumbnail, thumbnail_name(id));
    EXPECT_TRUE(std::filesystem::exists(kGoldenDir / entry.thumbnail)) << entry.thumbnail;
    named.insert(entry.thumbnail);
  }
  for (const auto& f : std::filesystem::directory_iterator(kGoldenDir / "thumbs"))
    EXPECT_TRUE(named.count("thumbs/" + f.path().filename().string()))
        << f.path() << " belongs to no entry: " << kUpdateHint;
}

}  // namespace
}  // namespace toptrace::golden
