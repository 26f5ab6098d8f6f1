// Determinism and backends: one scene rendered in two separate processes gives the same bytes;
// OSMesa and EGL give the same picture within a small per-pixel tolerance; shaders are built in.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "options/names.hpp"
#include "render/embedded_shaders.hpp"
#include "render/renderer.hpp"
#include "render/shader_source.hpp"
#include "synthetic_motion.hpp"
#include "util/error.hpp"
#include "viz/build_frame.hpp"

namespace toptrace::render {
namespace {

namespace fs = std::filesystem;

std::vector<char> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// FNV-1a 64: printed so a failure says how the outputs differ, equality is checked bytewise.
std::uint64_t fnv1a(const std::vector<char>& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

// Runs the render_still helper in its own process; returns its exit status.
int render_in_process(const fs::path& out, const std::string& backend) {
  const std::string command = std::string("'") + RENDER_STILL_PATH + "' '" + out.string() +
                              "' --raw --size 640x360 --t 4.2 --backend " + backend +
                              " > /dev/null";
  return std::system(command.c_str());
}

bool backend_available(options::Backend b, std::string& why) {
  try {
    options::RenderOptions ro;
    ro.width = ro.height = 16;
    ro.backend = b;
    Renderer r(ro);
    return true;
  } catch (const RuntimeError& e) {
    why = e.what();
    return false;
  }
}

class TwoProcesses : public ::testing::TestWithParam<const char*> {};

TEST_P(TwoProcesses, GiveIdenticalPixels) {
  const std::string backend = GetParam();
  std::string why;
  if (!backend_available(*options::backend_named(backend), why)) GTEST_SKIP() << why;
  const fs::path dir = fs::path(::testing::TempDir()) / ("toptrace_render_" + backend);
  fs::create_directories(dir);
  const fs::path a = dir / "a.rgba", b = dir / "b.rgba";
  ASSERT_EQ(render_in_process(a, backend), 0);
  ASSERT_EQ(render_in_process(b, backend), 0);
  const auto bytes_a = read_bytes(a), bytes_b = read_bytes(b);
  ASSERT_EQ(bytes_a.size(), 640u * 360u * 4u);
  EXPECT_EQ(fnv1a(bytes_a), fnv1a(bytes_b));
  EXPECT_TRUE(bytes_a == bytes_b);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Backends, TwoProcesses, ::testing::Values("osmesa", "egl"));

TEST(Backends, OSMesaAndEglAgreeWithinTolerance) {
  std::string why;
  if (!backend_available(options::Backend::EGL, why)) GTEST_SKIP() << "EGL: " << why;
  const toptrace::testing::SyntheticTop top;
  std::vector<double> times;
  const auto trace = top.trace(4.2, 2000, &times);
  const viz::FrameScene f = viz::build_frame(top.rotation(4.2), {0, 0, 1}, trace, {}, times);
  options::RenderOptions ro;
  ro.width = 640;
  ro.height = 360;
  Renderer osmesa(ro);
  ro.backend = options::Backend::EGL;
  Renderer egl(ro);
  const Image a = osmesa.render(f);
  const Image b = egl.render(f);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  int worst = 0;
  double sum = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    const int d = std::abs(a.rgba[i] - b.rgba[i]);
    worst = std::max(worst, d);
    sum += d;
  }
  EXPECT_LE(worst, 8) << "largest channel difference";
  EXPECT_LE(sum / static_cast<double>(a.rgba.size()), 0.05) << "mean channel difference";
  // Rendering with the first renderer again after the second is made still works.
  EXPECT_EQ(osmesa.render(f).rgba, a.rgba);
  EXPECT_NE(egl.description().find("egl"), std::string::npos);
}

TEST(Shaders, AllAreBuiltInAndAFolderOverrideIsStrict) {
  for (const char* name : {"mesh.vert", "mesh.frag", "line.vert", "line.frag"}) {
    const auto text = embedded_shader(name);
    EXPECT_NE(text.find("#version 330 core"), std::string::npos) << name;
    // The built-in copy is the file in shaders/.
    std::ifstream in(fs::path(TOPTRACE_SOURCE_DIR) / "shaders" / name, std::ios::binary);
    const std::string file{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    EXPECT_EQ(text, file) << name;
  }
  EXPECT_TRUE(embedded_shader("nope.frag").empty());
  EXPECT_THROW(shader_source("mesh.vert", "/nonexistent-folder"), RuntimeError);
  EXPECT_EQ(shader_source("mesh.vert", fs::path(TOPTRACE_SOURCE_DIR) / "shaders"),
            std::string(embedded_shader("mesh.vert")));
}

}  // namespace
}  // namespace toptrace::render
