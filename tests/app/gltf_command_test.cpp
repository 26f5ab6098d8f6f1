// `toptrace render --gltf` and `[[output]] kind = "gltf"` through the binary: the Khronos glTF
// Validator finds no error and no warning in the file of any shipped scene; the body node's
// rotation, interpolated as glTF says (slerp, written out in gltf_reading.hpp), equals R(t) of
// `toptrace simulate` at five times; a 30 s motion's file size; the flags and paths checked as
// --png's.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <regex>

#include "csv_rows.hpp"
#include "gltf_reading.hpp"
#include "gltf_validator.hpp"
#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
const fs::path kScenes = fs::path(TOPTRACE_SOURCE_DIR) / "scenes";

#define SKIP_WITHOUT_VALIDATOR()                                                        \
  if (const std::string why = toptrace::testing::why_no_gltf_validator(); !why.empty()) \
  GTEST_SKIP() << why << "; the glTF files were not validated"

tinygltf::Model load_glb(const fs::path& file) {
  tinygltf::Model model;
  std::string err, warn;
  tinygltf::TinyGLTF loader;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, file.string())) << file << ": " << err;
  return model;
}

std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  return toptrace::testing::read_accessor<float>(m, accessor);
}

// The body node's rotation at t, as the glTF specification interpolates a LINEAR rotation
// channel: slerp between the keys around t (the keys are within 90° of each other).
Eigen::Matrix3d body_rotation(const tinygltf::Model& m, double t) {
  const tinygltf::AnimationSampler& s = m.animations.at(0).samplers.at(0);
  const std::vector<float> times = floats(m, s.input), q = floats(m, s.output);
  const std::size_t i = static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin(), 1,
                                 static_cast<std::ptrdiff_t>(times.size()) - 1));
  const double u = (t - times[i - 1]) / (times[i] - times[i - 1]);
  const Eigen::Quaterniond a(q[4 * i - 1], q[4 * i - 4], q[4 * i - 3], q[4 * i - 2]);
  const Eigen::Quaterniond b(q[4 * i + 3], q[4 * i], q[4 * i + 1], q[4 * i + 2]);
  return toptrace::testing::spec_slerp(a.normalized(), b.normalized(), u)
      .normalized()
      .toRotationMatrix();
}

// "slerp within 0.083° of R(t)" in the command's output.
double printed_worst_deg(const std::string& err) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(err, m, std::regex(R"(slerp within ([0-9.e+-]+)° of R\(t\))")))
      << err;
  return m.empty() ? 1e9 : std::stod(m[1]);
}

TEST(GltfCommand, EveryShippedSceneGivesAFileTheValidatorPasses) {
  SKIP_WITHOUT_VALIDATOR();
  const TempDir dir("gltf-scenes");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kScenes)) {
    if (e.path().extension() != ".toml") continue;
    const fs::path glb = dir / (e.path().stem().string() + ".glb");
    const RunResult r = run_toptrace("render " + e.path().string() + " --gltf " + glb.string());
    ASSERT_EQ(r.exit_code, 0) << e.path() << ": " << r.err;
    EXPECT_LE(printed_worst_deg(r.err), 0.1) << e.path();
    files.push_back(glb);
  }
  ASSERT_GE(files.size(), 20u);
  for (const toptrace::testing::GltfReport& report : toptrace::testing::validate_gltf(files)) {
    EXPECT_EQ(report.errors, 0) << report.file << ":\n" << report.messages;
    EXPECT_EQ(report.warnings, 0) << report.file << ":\n" << report.messages;
    EXPECT_EQ(report.info.value("animationCount", 0), 1) << report.file;
  }
}

class BodyRotation : public ::testing::TestWithParam<const char*> {};

TEST_P(BodyRotation, EqualsSimulatesRAtFiveTimes) {
  const TempDir dir("gltf-rotation");
  const fs::path scene = kScenes / GetParam();
  const RunResult r =
      run_toptrace("render " + scene.string() + " --gltf " + (dir / "m.glb").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const tinygltf::Model m = load_glb(dir / "m.glb");
  const std::vector<float> times = floats(m, m.animations.at(0).samplers.at(0).input);
  const double span = times.back();
  // simulate samples its own integration at t = k dt: five of them spread over the animation,
  // none on a key.
  const RunResult sim = run_toptrace("simulate " + scene.string() + " --format csv --dt 0.001");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const Csv csv = parse_csv(sim.out);
  int compared = 0;
  for (const double fraction : {0.11, 0.29, 0.47, 0.73, 0.97}) {
    const auto row = static_cast<std::size_t>(std::lround(fraction * span / 0.001));
    ASSERT_LT(row, csv.rows.size());
    const std::vector<double>& x = csv.rows[row];
    Eigen::Matrix3d R;
    R << x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9];
    // 0.1°: the keys' promise; float32 keys and times add < 1e-4°.
    EXPECT_LE(toptrace::testing::rotation_angle_deg(body_rotation(m, x[0]), R), 0.1 + 1e-4)
        << "t = " << x[0];
    ++compared;
  }
  EXPECT_EQ(compared, 5);
}

INSTANTIATE_TEST_SUITE_P(Scenes, BodyRotation,
                         ::testing::Values("awakened_n10.toml", "asymmetric_offaxis.toml",
                                           "inclined_C_fast.toml", "tumbling_free.toml"));

TEST(GltfCommand, ThirtySecondsOfAnAwakenedTopFitInOneMebibyte) {
  SKIP_WITHOUT_VALIDATOR();
  const TempDir dir("gltf-30s");
  const RunResult r = run_toptrace("render " + (kScenes / "awakened_n10.toml").string() +
                                   " --duration 30 --gltf " + (dir / "m.glb").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto bytes = fs::file_size(dir / "m.glb");
  RecordProperty("bytes", std::to_string(bytes));
  std::cout << "30 s of awakened_n10: " << bytes << " bytes; " << r.err;
  EXPECT_LE(bytes, 1u << 20);  // the bound docs/scenes.md states (560 KiB measured)
  EXPECT_LE(printed_worst_deg(r.err), 0.1);
  const auto report = toptrace::testing::validate_gltf({dir / "m.glb"});
  EXPECT_EQ(report.at(0).errors, 0) << report.at(0).messages;
  EXPECT_EQ(report.at(0).warnings, 0) << report.at(0).messages;
  const tinygltf::Model m = load_glb(dir / "m.glb");
  EXPECT_FLOAT_EQ(floats(m, m.animations.at(0).samplers.at(0).input).back(), 30.0f);
}

TEST(GltfCommand, SceneOutputsAndSweepsWriteIt) {
  const TempDir dir("gltf-outputs");
  const std::string scene =
      dir.write("top.toml",
                "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
                "[initial]\nmotion = \"awakened\"\npsi_dot = \"10 rev/s\"\ntheta_dot = 0.2\n"
                "[simulation]\nduration = 0.8\n[render]\nsize = \"160x120\"\n"
                "[[output]]\nkind = \"png\"\npath = \"end.png\"\n"
                "[[output]]\nkind = \"gltf\"\npath = \"3d/motion.glb\"\n")
          .string();
  RunResult r = run_toptrace("render " + scene + " -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "end.png"));
  EXPECT_TRUE(fs::exists(dir / "out" / "3d" / "motion.glb"));
  EXPECT_NE(r.err.find("wrote " + (dir / "out" / "3d" / "motion.glb").string() + ": "),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(has_temp_files(dir / "out"));
  // A sweep's job writes the scene's outputs and lists them in its result.json.
  const std::string sweep = dir.write("sweep.toml",
                                      "scene = \"top.toml\"\n[vary]\n"
                                      "\"initial.psi_dot\" = [\"10 rev/s\", \"20 rev/s\"]\n")
                                .string();
  r = run_toptrace("sweep " + sweep + " -o " + (dir / "sweep").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* job : {"job-0000", "job-0001"}) {
    EXPECT_TRUE(fs::exists(dir / "sweep" / job / "3d" / "motion.glb")) << job;
    const auto result = nlohmann::json::parse(read_file(dir / "sweep" / job / "result.json"));
    const auto outputs = result.at("outputs").get<std::vector<std::string>>();
    EXPECT_NE(std::find(outputs.begin(), outputs.end(), "3d/motion.glb"), outputs.end()) << job;
  }
  // The memory estimate knows the job.
  r = run_toptrace("render " + scene + " -o " + (dir / "out").string() + " --estimate-memory");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("needs about"), std::string::npos) << r.out;
}

TEST(GltfCommand, FlagsAndPathsAreCheckedAsPngAndMp4s) {
  const TempDir dir("gltf-flags");
  const std::string top = (kScenes / "awakened_n10.toml").string();
  const std::string o = " -o " + (dir / "out").string();
  struct Case {
    std::string args;
    std::string message;
  };
  fs::create_directories(dir / "out");
  fs::create_directories(dir / "elsewhere");
  fs::create_symlink(dir / "elsewhere", dir / "out" / "link");
  const std::vector<Case> cases = {
      {"--gltf m.gltf" + o, "--gltf: found \"m.gltf\", expected a file name ending in .glb"},
      {"--gltf ../m.glb" + o, "--gltf"},
      {"--gltf /tmp/m.glb" + o, "--gltf"},
      {"--gltf link/m.glb" + o, "symbolic link"},
      {"--gltf m.glb --segment 1/2 --mp4 a.mp4" + o, "--segment: only with --mp4 (and without"},
      {"--gltf m.glb --duration 9000" + o, "--duration: found 9000"},
      {"--gltf m.glb --at 0.5" + o, "--at: only with --png"},
      {top + " --gltf m.glb" + o, "--png, --mp4, --frames and --gltf take one scene; found 2"},
  };
  for (const Case& c : cases) {
    const RunResult r = run_toptrace("render " + top + " " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_TRUE(TempDir::entries_of(dir / "elsewhere").empty());
  EXPECT_FALSE(has_temp_files(dir / "out"));
}

}  // namespace
}  // namespace toptrace::app
