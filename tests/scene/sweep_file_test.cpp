// Sweep files: the jobs they make (product, zip), and every refusal named by file, line, key and
// job before anything runs.
#include "scene/sweep_file.hpp"

#include <gtest/gtest.h>

#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::scene {
namespace {

constexpr const char* kScene =
    "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
    "[initial]\nmotion = \"awakened\"\npsi_dot = \"10 rev/s\"\ntheta_dot = 0.2\n"
    "[simulation]\nduration = 0.5\n";

struct Files {
  toptrace::testing::TempDir dir{"sweep-file"};
  Files() { dir.write("scene.toml", kScene); }
  std::filesystem::path sweep(const std::string& text) { return dir.write("s.toml", text); }
};

std::string sweep_file_refusal(const std::filesystem::path& file) {
  try {
    load_sweep(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SweepFile, ProductVariesTheFirstKeySlowestInFileOrder) {
  Files f;
  // theta_dot is written first: it varies slowest, whatever the keys' alphabetical order.
  const Sweep s =
      load_sweep(f.sweep("scene = \"scene.toml\"\n[vary]\n\"initial.theta_dot\" = [0.1, 0.2]\n"
                         "\"initial.psi_dot\" = [\"10 rev/s\", \"16 rev/s\", \"20 rev/s\"]\n"));
  ASSERT_EQ(s.jobs.size(), 6u);
  EXPECT_EQ(s.keys, (std::vector<std::string>{"initial.theta_dot", "initial.psi_dot"}));
  EXPECT_EQ(s.jobs[0].values, (std::vector<std::string>{"0.1", "\"10 rev/s\""}));
  EXPECT_EQ(s.jobs[2].values, (std::vector<std::string>{"0.1", "\"20 rev/s\""}));
  EXPECT_EQ(s.jobs[3].values, (std::vector<std::string>{"0.2", "\"10 rev/s\""}));
  EXPECT_EQ(s.jobs[5].folder, "job-0005");
  EXPECT_EQ(s.scene, f.dir.path() / "scene.toml");
}

TEST(SweepFile, ZipTakesTheIthValueOfEveryList) {
  Files f;
  const Sweep s = load_sweep(f.sweep(
      "scene = \"scene.toml\"\ncombine = \"zip\"\n[vary]\n\"initial.psi_dot\" = [\"10 rev/s\", "
      "\"16 rev/s\"]\n\"render.size\" = [\"320x240\", \"640x480\"]\n"));
  ASSERT_EQ(s.jobs.size(), 2u);
  EXPECT_EQ(s.jobs[1].variant.describe(),
            "initial.psi_dot = \"16 rev/s\", render.size = \"640x480\"");
}

TEST(SweepFile, RefusesBadSweepsNamingFileLineKeyAndJob) {
  Files f;
  EXPECT_NE(sweep_file_refusal(f.sweep("scene = \"scene.toml\"\n[vary]\n"))
                .find("s.toml:2:1: vary: found an empty sweep"),
            std::string::npos);
  EXPECT_NE(
      sweep_file_refusal(f.sweep("scene = \"scene.toml\"\n")).find("missing required key 'vary'"),
      std::string::npos);
  EXPECT_NE(
      sweep_file_refusal(f.sweep("scene = \"nope.toml\"\n[vary]\n\"initial.psi_dot\" = [1]\n"))
          .find("s.toml:1:9: scene: found \"nope.toml\", which names no file"),
      std::string::npos);
  // A name longer than the file system allows is refused the same way, with the reason (the
  // sweep fuzzer's crash: the file-system query threw).
  const std::string long_name(300, 'a');
  const std::string refusal = sweep_file_refusal(
      f.sweep("scene = \"" + long_name + ".toml\"\n[vary]\n\"initial.psi_dot\" = [1]\n"));
  EXPECT_NE(
      refusal.find("s.toml:1:9: scene: found \"" + long_name + ".toml\", which names no file"),
      std::string::npos)
      << refusal;
  EXPECT_NE(refusal.find("File name too long"), std::string::npos) << refusal;
  // A key the scene does not have, at the value's line in the sweep file.
  EXPECT_NE(
      sweep_file_refusal(f.sweep("scene = \"scene.toml\"\n[vary]\n\"initial.psi_dott\" = [1, 2]\n"))
          .find("s.toml:3:23: initial.psi_dott: unknown key 'psi_dott' (did you mean "
                "'psi_dot'?)"),
      std::string::npos)
      << sweep_file_refusal(
             f.sweep("scene = \"scene.toml\"\n[vary]\n\"initial.psi_dott\" = [1, 2]\n"));
  // A value the scene refuses: where it is written, its key, and the job.
  const std::string bad = sweep_file_refusal(f.sweep(
      "scene = \"scene.toml\"\n[vary]\n\"initial.psi_dot\" = [\"10 rev/s\", \"-5 furlongs\"]\n"));
  EXPECT_NE(bad.find("s.toml:3:34: initial.psi_dot: found the string \"-5 furlongs\""),
            std::string::npos)
      << bad;
  EXPECT_NE(bad.find("(job 1 of 2: initial.psi_dot = \"-5 furlongs\")"), std::string::npos) << bad;
  // zip with lists of different lengths.
  EXPECT_NE(sweep_file_refusal(f.sweep("scene = \"scene.toml\"\ncombine = \"zip\"\n[vary]\n"
                                       "\"initial.psi_dot\" = [\"10 rev/s\", \"16 rev/s\"]\n"
                                       "\"initial.theta_dot\" = [0.1]\n"))
                .find("initial.theta_dot: found 1 value, expected 2 like \"initial.psi_dot\""),
            std::string::npos);
  EXPECT_NE(
      sweep_file_refusal(
          f.sweep("scene = \"scene.toml\"\ncombine = \"all\"\n[vary]\n\"initial.psi_dot\" = [1]\n"))
          .find("combine: found \"all\", expected one of: \"product\", \"zip\""),
      std::string::npos);
  EXPECT_NE(sweep_file_refusal(f.sweep("scene = \"scene.toml\"\nvary = 3\n"))
                .find("vary: found the integer 3"),
            std::string::npos);
}

// A product over the job cap is refused at [vary] before a scene is built (zip's cap is tested
// through the binary: ReadBack.SweepFlagsAndSlurmVariablesThatContradictThemselvesAreRefused).
TEST(SweepFile, AProductOverTheJobCapIsRefusedAtVary) {
  Files f;
  const auto list = [](std::size_t n) {
    std::string values = "[0.1";
    for (std::size_t i = 1; i < n; ++i) values += ", 0.1";
    return values + "]";
  };
  const std::string product = sweep_file_refusal(
      f.sweep("scene = \"scene.toml\"\n[vary]\n\"initial.theta_dot\" = " + list(400) +
              "\n\"initial.psi_dot\" = " + list(400) + "\n"));
  EXPECT_NE(product.find("s.toml:2:1: vary: found 160000 jobs, expected at most 100000"),
            std::string::npos)
      << product.substr(0, 300);
}

// A setting whose table the scene lacks makes that table; a refusal of it points at the setting
// in the sweep file, not at line 1 of the scene (issue 20).
TEST(SweepFile, ARefusalOfATableTheSweepMadePointsIntoTheSweepFile) {
  Files f;
  const std::string unknown =
      sweep_file_refusal(f.sweep("scene = \"scene.toml\"\n[vary]\n\"trace.width\" = [2]\n"));
  EXPECT_NE(unknown.find("s.toml:3:18: trace: unknown key 'trace'"), std::string::npos) << unknown;
  EXPECT_EQ(unknown.find("scene.toml:1:"), std::string::npos) << unknown;
  const std::string inner =
      sweep_file_refusal(f.sweep("scene = \"scene.toml\"\n[vary]\n\"gravity.gee\" = [9.81]\n"));
  EXPECT_NE(inner.find("s.toml:3:18: gravity.gee: unknown key 'gee'"), std::string::npos) << inner;
}

}  // namespace
}  // namespace toptrace::scene
