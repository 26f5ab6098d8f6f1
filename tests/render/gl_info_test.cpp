// What GL a renderer runs on, as the hash libraries record it: the description split into
// renderer and version, and a probe that makes a context only to ask.
#include "render/gl_info.hpp"

#include <gtest/gtest.h>

#include "render/renderer.hpp"

namespace toptrace::render {
namespace {

TEST(GlInfo, SplitsTheDescriptionIntoRendererAndVersion) {
  const GlInfo g = parse_gl_description(
      "osmesa: llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6",
      options::Backend::OSMesa);
  EXPECT_EQ(g.backend, "osmesa");
  EXPECT_EQ(g.renderer, "llvmpipe (LLVM 15.0.6, 256 bits)");
  EXPECT_EQ(g.version, "4.5 (Core Profile) Mesa 22.3.6");
  // Another layout is kept whole, so it still has to match exactly.
  const GlInfo other = parse_gl_description("something else", options::Backend::EGL);
  EXPECT_EQ(other.backend, "egl");
  EXPECT_EQ(other.renderer, "something else");
  EXPECT_EQ(other.version, "");
}

TEST(GlInfo, TheProbeSaysWhatARendererSays) {
  options::RenderOptions o;
  o.width = 64;
  o.height = 64;
  const Renderer renderer(o);
  const GlInfo expected = gl_info(renderer);
  EXPECT_FALSE(expected.renderer.empty());
  EXPECT_NE(renderer.description().find(expected.renderer), std::string::npos);
  EXPECT_NE(renderer.description().find("OpenGL " + expected.version), std::string::npos);
  const std::optional<GlInfo> probed = probe_gl(options::Backend::OSMesa);
  ASSERT_TRUE(probed.has_value());
  EXPECT_EQ(probed->renderer, expected.renderer);
  EXPECT_EQ(probed->version, expected.version);
  EXPECT_EQ(probed->backend, "osmesa");
}

}  // namespace
}  // namespace toptrace::render
