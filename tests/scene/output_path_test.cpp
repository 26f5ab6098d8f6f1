// Output paths in scenes stay inside the output folder.
#include "scene/output_path.hpp"

#include <gtest/gtest.h>

#include "util/error.hpp"

namespace toptrace::scene {
namespace {

std::string output_path_refusal(std::string_view relative) {
  try {
    resolve_output_path("/tmp/out", relative, "scene.toml:7:8: output[0].file");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted " << relative;
  return {};
}

TEST(OutputPath, JoinsRelativePaths) {
  EXPECT_EQ(resolve_output_path("/tmp/out", "a.png", "w"), std::filesystem::path("/tmp/out/a.png"));
  EXPECT_EQ(resolve_output_path("out", "frames/f.png", "w"),
            std::filesystem::path("out/frames/f.png"));
  EXPECT_EQ(resolve_output_path("out", "./v..mp4", "w"), std::filesystem::path("out/./v..mp4"));
}

TEST(OutputPath, RefusesAbsolutePaths) {
  const std::string m = output_path_refusal("/etc/passwd");
  EXPECT_EQ(m.rfind("scene.toml:7:8: output[0].file: found \"/etc/passwd\"", 0), 0u) << m;
  EXPECT_NE(m.find("relative to the output folder"), std::string::npos) << m;
}

TEST(OutputPath, RefusesParentComponents) {
  for (std::string_view p : {"../x.png", "a/../../x.png", "a/..", ".."}) {
    const std::string m = output_path_refusal(p);
    EXPECT_NE(m.find("no '..' component"), std::string::npos) << m;
    EXPECT_NE(m.find("output[0].file"), std::string::npos) << m;
  }
}

TEST(OutputPath, RefusesEmpty) {
  EXPECT_NE(output_path_refusal("").find("found an empty path"), std::string::npos);
}

}  // namespace
}  // namespace toptrace::scene
