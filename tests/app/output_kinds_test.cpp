// Every output kind of the one table (scene/output_kinds.hpp), through the binary: the plan's one
// list of outputs is what confinement, the check that no output is an input, the memory estimate
// and the sweep's listing walk, so a kind added as a row (and its writer) cannot be missed by any
// of them. Each test loops over the table itself: a new row is tested without a new line here,
// except its words in the memory estimate (kEstimateWords, which fails until it has them).
#include "scene/output_kinds.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;

// A small awakened top whose one output is of `kind` at `path`.
std::string scene_with_one_output_of(const scene::OutputKindSpec& kind, const std::string& path) {
  return "title = \"Kinds\"\n[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
         "[initial]\nmotion = \"awakened\"\npsi_dot = \"10 rev/s\"\ntheta_dot = 0.2\n"
         "[simulation]\nduration = 0.2\n[render]\nsize = \"64x48\"\n[animation]\nfps = 10\n"
         "[[output]]\nkind = \"" +
         std::string(kind.name) + "\"\npath = \"" + path + "\"\n";
}

// A path of `stem` that names what the kind writes: a file with its extension, or a folder.
std::string path_of(const scene::OutputKindSpec& kind, const std::string& stem) {
  return stem + std::string(kind.extension);
}

// What each kind's writer adds to `render --estimate-memory`'s largest job.
const std::map<std::string, std::string> kEstimateWords = {
    {"png", "64x48 still"},
    {"mp4", "64x48 animation, MP4 preset"},
    {"frames", "64x48 animation, PNG frames"},
    {"gltf", "glTF file"},
};

TEST(OutputKinds, EveryKindIsConfinedToTheOutputFolder) {
  for (const scene::OutputKindSpec& kind : scene::output_kind_specs()) {
    SCOPED_TRACE(std::string(kind.name));
    TempDir dir("kinds-confined");
    const fs::path out = dir / "out", elsewhere = dir / "elsewhere";
    fs::create_directories(out);
    fs::create_directories(elsewhere);
    fs::create_directory_symlink(elsewhere, out / "link");
    const fs::path scene =
        dir.write("scene.toml", scene_with_one_output_of(kind, path_of(kind, "link/escape")));
    const RunResult r = run_toptrace("render " + scene.string() + " -o " + out.string() + " -q");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("refusing to write through the symbolic link " + (out / "link").string()),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::is_empty(elsewhere)) << "something was written outside the output folder";
  }
}

TEST(OutputKinds, EveryKindIsRefusedWhereItWouldReplaceTheScene) {
  for (const scene::OutputKindSpec& kind : scene::output_kind_specs()) {
    SCOPED_TRACE(std::string(kind.name));
    TempDir dir("kinds-input");
    // The scene file is where its own output would go.
    const std::string name = path_of(kind, "top");
    const fs::path scene = dir.write(name, scene_with_one_output_of(kind, name));
    const std::string before = read_file(scene);
    const RunResult r = run_toptrace("render " + scene.string() + " -o " + dir.path().string());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("render: " + (dir / name).string() + " is also an input (" +
                         scene.string() + "); choose another output"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(read_file(scene), before);
    EXPECT_EQ(TempDir::entries_of(dir.path()), std::vector<std::string>{name});
  }
}

TEST(OutputKinds, EveryKindIsInTheMemoryEstimate) {
  for (const scene::OutputKindSpec& kind : scene::output_kind_specs()) {
    SCOPED_TRACE(std::string(kind.name));
    const auto words = kEstimateWords.find(std::string(kind.name));
    ASSERT_NE(words, kEstimateWords.end()) << "a kind without its words in kEstimateWords";
    TempDir dir("kinds-estimate");
    const fs::path scene =
        dir.write("scene.toml", scene_with_one_output_of(kind, path_of(kind, "out")));
    const RunResult r = run_toptrace("render " + scene.string() + " -o " + (dir / "o").string() +
                                     " --estimate-memory");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("trajectory ("), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(", " + words->second), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir / "o")) << "an estimate writes nothing";
  }
}

TEST(OutputKinds, EveryKindIsWrittenAndListedBySweep) {
  for (const scene::OutputKindSpec& kind : scene::output_kind_specs()) {
    SCOPED_TRACE(std::string(kind.name));
    TempDir dir("kinds-sweep");
    const std::string name = path_of(kind, "top");
    dir.write("top.toml", scene_with_one_output_of(kind, name));
    const fs::path sweep = dir.write(
        "sweep.toml", "scene = \"top.toml\"\n[vary]\n\"initial.psi_dot\" = [\"10 rev/s\"]\n");
    const RunResult r =
        run_toptrace("sweep " + sweep.string() + " -o " + (dir / "s").string() + " -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const fs::path job = dir / "s" / "job-0000";
    EXPECT_EQ(TempDir::entries_of(job), (std::vector<std::string>{"result.json", name}));
    EXPECT_EQ(kind.extension.empty(), fs::is_directory(job / name));
    const nlohmann::json result = nlohmann::json::parse(read_file(job / "result.json"));
    EXPECT_EQ(result.at("outputs"), nlohmann::json::array({name}));
  }
}

// One path from plan to pixels: a figure set's video is the MP4 `render --mp4` writes of its scene,
// byte for byte, the scene [animation].beside names drawn beside it as render draws it.
TEST(OutputKinds, AFigureSetsVideoIsTheVideoRenderWritesBesideIncluded) {
  TempDir dir("kinds-figure-video");
  const std::string top =
      "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n[initial]\n"
      "motion = \"sleeping\"\nomega3 = \"5 rev/s\"\n[simulation]\nduration = 0.3\n"
      "[render]\nsize = \"96x64\"\n[animation]\nfps = 10\n";
  dir.write("right.toml", "title = \"Right\"\n" + top);
  fs::create_directories(dir / "set");
  dir.write("set/figures.toml", "title = \"T\"\n");
  const fs::path left = dir.write("set/left.toml",
                                  "# Video: \"Two tops.\"\n# Shows: two sleeping tops, (an4).\n"
                                  "title = \"Left\"\n" +
                                      top +
                                      "beside = \"../right.toml\"\n[figure]\nname = \"left\"\n"
                                      "kind = \"video\"\n");
  RunResult r = run_toptrace("figures --scenes " + (dir / "set").string() + " -o " +
                             (dir / "out").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_toptrace("render " + left.string() + " --mp4 " + (dir / "render.mp4").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string video = read_file(dir / "out" / "left.mp4");
  EXPECT_FALSE(video.empty());
  EXPECT_TRUE(video == read_file(dir / "render.mp4")) << "the figure's video is not render's";
  // Without the scene beside, the same scene's video is another: the figure's draws it.
  std::string alone = read_file(left);
  alone.erase(alone.find("beside = "), std::string("beside = \"../right.toml\"\n").size());
  const fs::path lone = dir.write("lone.toml", alone);
  r = run_toptrace("render " + lone.string() + " --mp4 " + (dir / "alone.mp4").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(video == read_file(dir / "alone.mp4"));
}

}  // namespace
}  // namespace toptrace::app
