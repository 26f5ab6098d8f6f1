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

#include "golden_entries.hpp"
#include "golden_library.hpp"
#include "golden_reconcile.hpp"
#include "golden_render.hpp"
#include "media/png.hpp"
#include "regression/failure_report.hpp"

namespace toptrace::golden {
namespace {

const std::filesystem::path kSource = TOPTRACE_SOURCE_DIR;
const std::filesystem::path kGoldenDir = golden_dir(kSource);
const std::filesystem::path kLibraryFile = library_file(kSource);
struct Cases {
  std::vector<Case> cases;
  std::string library_error;
};

const Cases& all_cases() {
  static const Cases cached = [] {
    Cases c;
    regression::HashLibrary library;
    try {
      library = regression::read_hash_library(kLibraryFile);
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

// The first baseline's thumbnail, to show.
std::optional<Image> baseline_thumbnail(const regression::LibraryEntry& baseline) {
  const std::filesystem::path file = kGoldenDir / baseline.baselines.front().thumbnail;
  if (!std::filesystem::exists(file)) return std::nullopt;
  return media::read_png(file);
}

class GoldenImage : public ::testing::TestWithParam<Case> {
 protected:
  const regression::FailureReport report_{
      TOPTRACE_GOLDEN_FAILURES, "Golden image failures",
      "<p>Baseline thumbnails come from tests/golden/thumbs/. If a change is intended, run "
      "<code>scripts/update-golden.sh</code> and commit tests/golden/.</p>"};

  void SetUp() override {
    std::vector<std::string> ids;
    for (const Case& c : all_cases().cases) ids.push_back(c.id);
    report_.keep_only(ids);
  }

  void fail(const Case& c, const std::string& message, std::optional<Image> result,
            std::optional<Image> thumb, const std::string& check = "") {
    const regression::ReportRow row{c.id,
                                    c.spec ? c.spec->scene : (c.baseline ? c.baseline->file : ""),
                                    "failed", check, message};
    const std::filesystem::path index =
        report_.add(row, {std::move(result), std::nullopt, std::move(thumb),
                          golden_tolerance().thumbnail_threshold});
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
      GoldenRenderer renderer(frames.scene(), frames.right_scene());
      result = render_entry(*c.spec, frames, renderer, kSource);
    }
    fail(c, problem, std::move(result),
         c.baseline ? baseline_thumbnail(*c.baseline) : std::nullopt);
    return;
  }
  const EntrySpec& spec = *c.spec;
  const regression::LibraryEntry& baseline = *c.baseline;
  SceneFrames frames(scene::load_scene(kSource / spec.scene));
  GoldenRenderer renderer(frames.scene(), frames.right_scene());
  const Image result = render_entry(spec, frames, renderer, kSource);
  // Texts are exact: a thumbnail cannot show a wrong sign, exponent or label.
  const std::string text = text_problem(baseline.text, frames.text_of(spec));
  std::vector<Image> thumbs;
  for (const regression::Baseline& b : baseline.baselines)
    thumbs.push_back(media::read_png(kGoldenDir / b.thumbnail));

  const regression::HashLibrary library = regression::read_hash_library(kLibraryFile);
  const regression::EntryCheck check = regression::check_entry(
      baseline, thumbs, regression::digest(result, golden_tolerance().thumbnail_side),
      kGoldenCheckMode, renderer.environment(), library.environments, golden_tolerance());
  std::cout << c.id << ": " << check.message << "\n";
  if (check.best.kind != regression::CheckKind::Exact)
    std::cout << "  environment: " << regression::describe(renderer.environment())
              << "; recorded with "
              << regression::describe(library.environments.at(
                     static_cast<std::size_t>(baseline.baselines[check.best.baseline].environment)))
              << ", so the exact hash is not required\n";
  if (!text.empty()) std::cout << "  " << text << "\n";
  if (check.pass && text.empty()) {
    report_.clear(c.id);
    return;
  }
  if (check.pass) {
    fail(c, text + ". If intended: " + kUpdateHint, result, thumbs[check.best.baseline], "text");
    return;
  }
  fail(c,
       check.message +
           (check.best.perceptual.pass ? "" : std::string(". If intended: ") + kUpdateHint),
       result, thumbs[check.best.baseline], regression::check_kind_name(check.best.kind));
}

INSTANTIATE_TEST_SUITE_P(Library, GoldenImage, ::testing::ValuesIn(all_cases().cases), test_name);

TEST(GoldenLibrary, RecordsItsEnvironmentAndEveryThumbnail) {
  const regression::HashLibrary library = regression::read_hash_library(kLibraryFile);
  ASSERT_EQ(library.environments.size(), 1u);
  EXPECT_FALSE(library.environments[0].gl_renderer.empty());
  EXPECT_FALSE(library.environments[0].cpu_vendor.empty());
  EXPECT_FALSE(library.entries.empty());
  std::set<std::string> named;
  for (const auto& [id, entry] : library.entries) {
    ASSERT_EQ(entry.baselines.size(), 1u) << id;
    const std::string& thumb = entry.baselines[0].thumbnail;
    EXPECT_EQ(thumb, thumbnail_name(id));
    EXPECT_TRUE(std::filesystem::exists(kGoldenDir / thumb)) << thumb;
    named.insert(thumb);
  }
  for (const auto& f : std::filesystem::directory_iterator(kGoldenDir / "thumbs"))
    EXPECT_TRUE(named.count("thumbs/" + f.path().filename().string()))
        << f.path() << " belongs to no entry: " << kUpdateHint;
}

}  // namespace
}  // namespace toptrace::golden
