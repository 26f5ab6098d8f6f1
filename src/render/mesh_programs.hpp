#pragma once
// The mesh shader in its variants (lit, sectors, shadow, rim, edge, blur: see shaders/mesh.frag),
// each compiled on first use and kept; per-frame uniforms are sent to a variant once per frame.
#include <array>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <string>

#include "render/gl_objects.hpp"

namespace toptrace::render {

enum MeshFeature : unsigned {
  kLit = 1,      // TOPTRACE_LIT
  kSectors = 2,  // TOPTRACE_SECTORS
  kShadow = 4,   // TOPTRACE_SHADOW
  kRim = 8,      // TOPTRACE_RIM
  kEdge = 16,    // TOPTRACE_EDGE
  kBlur = 32,    // TOPTRACE_BLUR (with kSectors)
};

struct MeshUniforms {
  GLint model, normal_matrix, view_projection, color, sectors, palette_size, palette, light, eye,
      material, shadow_apex, shadow_base, shadow, sweep, period, cum, cum2;
};

// What every mesh of a frame shares.
struct MeshFrameUniforms {
  glm::mat4 view_projection{1.0f};
  glm::vec3 light{0.0f, 0.0f, 1.0f};  // world, toward the light
  glm::vec4 eye{0.0f};                // w = 1: position; w = 0: direction toward the viewer
  glm::vec4 material{0.0f};           // ambient, diffuse, specular, shininess
  glm::vec3 shadow_apex{0.0f};
  glm::vec3 shadow_base{0.0f};
  glm::vec2 shadow{0.0f};  // base radius, strength (0: none)
};

class MeshPrograms {
 public:
  MeshPrograms(const GlApi& gl, std::string vertex_text, std::string fragment_text);
  void begin_frame(const MeshFrameUniforms& frame);
  // Binds the variant with `features` (compiling it the first time) and returns its uniforms.
  const MeshUniforms& use(unsigned features);
  // Forget which program is bound (after another program was used).
  void unbind() { bound_ = -1; }

 private:
  struct Variant {
    GlProgram program;
    MeshUniforms u{};
    std::uint64_t frame = 0;
  };
  const GlApi& gl_;
  std::string vertex_, fragment_;
  std::array<std::unique_ptr<Variant>, 64> variants_;
  MeshFrameUniforms frame_;
  std::uint64_t frame_number_ = 0;
  int bound_ = -1;
};

}  // namespace toptrace::render
