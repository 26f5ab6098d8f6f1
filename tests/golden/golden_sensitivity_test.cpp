// The tests of the tests (issue 6): with real renders of a shipped scene at the golden size, the
// golden comparison must fail for changes a reader notices and pass for noise no reader sees.
#include <gtest/gtest.h>

#include <cstdio>

#include "golden_library.hpp"
#include "golden_render.hpp"
#include "regression/image_compare.hpp"
#include "regression/image_hash.hpp"
#include "synthetic_frames.hpp"
#include "viz/build_frame.hpp"

namespace toptrace::golden {
namespace {

// A shipped scene (k-up camera at an explicit position) and a test scene (orthographic orbit).
const char* const kScenes[] = {"scenes/inclined_C.toml", "tests/golden/scenes/orthographic.toml"};

class GoldenSensitivity : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    frames_ = std::make_unique<SceneFrames>(
        scene::load_scene(std::filesystem::path(TOPTRACE_SOURCE_DIR) / GetParam()));
    renderer_ = std::make_unique<GoldenRenderer>(frames_->scene());
    baseline_ = renderer_->render(still());
  }

  double t() const { return frames_->scene().simulation.duration; }
  viz::FrameScene still() const { return frames_->still(t()); }
  // The still with different view options.
  Image render_with(const options::ViewOptions& view) const {
    scene::Scene changed = frames_->scene();
    changed.rendering.view = view;
    return renderer_->render(SceneFrames(changed).still(t()));
  }
  options::ViewOptions view() const { return frames_->scene().rendering.view; }

  // The verdict of the golden suite for `result` against the baseline render, printed.
  regression::GoldenVerdict verdict(const Image& result, const char* what) const {
    const regression::ImageHashes h = regression::hash_image(baseline_);
    const regression::GoldenVerdict v = regression::check_golden(
        result, h.phash, h.dhash, media::thumbnail(baseline_), golden_tolerance());
    std::printf("%-20s pHash %2d dHash %2d, thumbnail pixels over: %4lld of %lld  %s\n", what,
                v.hashes.phash, v.hashes.dhash, static_cast<long long>(v.thumbnail_pixels_over),
                static_cast<long long>(v.thumbnail_pixels), v.pass ? "pass" : "FAIL");
    return v;
  }

  std::unique_ptr<SceneFrames> frames_;
  std::unique_ptr<GoldenRenderer> renderer_;
  Image baseline_;
};

TEST_P(GoldenSensitivity, TheSameRenderPassesExactly) {
  const Image again = renderer_->render(still());
  EXPECT_EQ(regression::pixel_sha256(again), regression::pixel_sha256(baseline_));
  const regression::GoldenVerdict v = verdict(again, "same render");
  EXPECT_TRUE(v.pass) << v.reason;
  EXPECT_EQ(v.thumbnail_pixels_over, 0);
}

TEST_P(GoldenSensitivity, PassesForUnitNoiseOnEveryPixel) {
  for (std::uint32_t seed = 0; seed < 5; ++seed) {
    const regression::GoldenVerdict v =
        verdict(media::testing::with_unit_noise(baseline_, seed), "±1 noise");
    EXPECT_TRUE(v.pass) << "seed " << seed << ": " << v.reason;
  }
}

TEST_P(GoldenSensitivity, PassesForLlvmpipeLikeEdgeJitter) {
  for (int levels = 1; levels <= 3; ++levels) {
    const regression::GoldenVerdict v =
        verdict(media::testing::with_edge_jitter(baseline_, levels, 7), "edge jitter ±1..3");
    EXPECT_TRUE(v.pass) << "±" << levels << ": " << v.reason;
  }
}

TEST_P(GoldenSensitivity, FailsForTheTraceInAnotherColour) {
  options::ViewOptions v = view();
  v.style.trace = rgb(0xc62828);
  v.style.trace_old = rgb(0xf2a7a7);
  EXPECT_FALSE(verdict(render_with(v), "trace in red").pass);
}

TEST_P(GoldenSensitivity, FailsForTheCameraTurnedTwoDegrees) {
  for (const double turn : {2.0, -2.0}) {
    options::ViewOptions v = view();
    turn_camera(v.camera, turn);
    EXPECT_FALSE(verdict(render_with(v), turn > 0 ? "azimuth +2 deg" : "azimuth -2 deg").pass);
  }
}

TEST_P(GoldenSensitivity, FailsForTheTraceMissing) {
  options::ViewOptions v = view();
  v.show.trace = false;
  EXPECT_FALSE(verdict(render_with(v), "no trace").pass);
}

TEST_P(GoldenSensitivity, FailsForTheSectorsGone) {
  options::ViewOptions plain = view();
  plain.style.cone_sectors = 0;
  EXPECT_FALSE(verdict(render_with(plain), "cone_sectors = 0").pass);
  options::ViewOptions one = view();
  one.style.cone_colors = {one.style.cone_colors.front()};
  EXPECT_FALSE(verdict(render_with(one), "one sector colour").pass);
}

TEST_P(GoldenSensitivity, FailsForALabelTextChanged) {
  viz::FrameScene frame = still();
  int changed = 0;
  for (viz::Label& label : frame.labels)
    if (label.text == "e₁") {
      label.text = "x₁";
      ++changed;
    }
  ASSERT_EQ(changed, 1) << "the still has one label e₁";
  // Labels scale with the image (9 px at 240 px): in the 160-px thumbnail the change is too
  // small for the image check, so the text check guards it.
  verdict(renderer_->render(frame), "label e1 -> x1");
  const std::string problem = text_problem(picture_text(still()), picture_text(frame));
  EXPECT_NE(problem.find("recorded \"label e₁\", now \"label x₁\""), std::string::npos) << problem;
}

// The HUD of an animation frame: a wrong sign of φ̇ or a wrong exponent of |E − E₀|/|E₀| fails the
// text check, naming the line; the same text passes.
TEST(GoldenText, FailsForAWrongSignOrExponentInTheHud) {
  SceneFrames frames(
      scene::load_scene(std::filesystem::path(TOPTRACE_SOURCE_DIR) / "scenes/awakened_n10.toml"));
  const EntrySpec spec{"awakened_n10.frame00054", "scenes/awakened_n10.toml", "frame", 0, 54, {}};
  const std::optional<std::string> text = frames.text_of(spec);
  ASSERT_TRUE(text.has_value());
  EXPECT_EQ(text_problem(text, frames.text_of(spec)), "");
  const std::size_t phi = text->find("φ̇      =   ");
  ASSERT_NE(phi, std::string::npos) << *text;  // positive φ̇ (an9): a space before the digits
  std::string flipped = *text;
  flipped.replace(phi + std::string("φ̇      =  ").size(), 1, "-");
  EXPECT_NE(text_problem(text, flipped).find("now \"φ̇      =  -"), std::string::npos);
  const std::size_t e = text->find("e-");
  ASSERT_NE(e, std::string::npos) << *text;
  std::string exponent = *text;
  exponent[e + 3] = exponent[e + 3] == '9' ? '8' : static_cast<char>(exponent[e + 3] + 1);
  EXPECT_NE(text_problem(text, exponent).find("|E − E₀|/|E₀|"), std::string::npos);
  EXPECT_NE(text_problem(text, std::nullopt), "");
}

std::string scene_name(const ::testing::TestParamInfo<const char*>& info) {
  return std::filesystem::path(info.param).stem().string();
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenSensitivity, ::testing::ValuesIn(kScenes), scene_name);

}  // namespace
}  // namespace toptrace::golden
