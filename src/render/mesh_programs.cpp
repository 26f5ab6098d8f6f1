#include "render/mesh_programs.hpp"

#include <glm/gtc/type_ptr.hpp>
#include <utility>

namespace toptrace::render {

namespace {

// The defines go right after the #version line, which must stay first.
std::string with_defines(const std::string& text, unsigned features) {
  std::string defines;
  if (features & kLit) defines += "#define TOPTRACE_LIT 1\n";
  if (features & kSectors) defines += "#define TOPTRACE_SECTORS 1\n";
  if (features & kShadow) defines += "#define TOPTRACE_SHADOW 1\n";
  if (features & kRim) defines += "#define TOPTRACE_RIM 1\n";
  if (features & kEdge) defines += "#define TOPTRACE_EDGE 1\n";
  if (features & kBlur) defines += "#define TOPTRACE_BLUR 1\n";
  const auto eol = text.find('\n');
  if (eol == std::string::npos) return text + "\n" + defines;
  return text.substr(0, eol + 1) + defines + text.substr(eol + 1);
}

}  // namespace

MeshPrograms::MeshPrograms(const GlApi& gl, std::string vertex_text, std::string fragment_text)
    : gl_(gl), vertex_(std::move(vertex_text)), fragment_(std::move(fragment_text)) {}

void MeshPrograms::begin_frame(const MeshFrameUniforms& frame) {
  frame_ = frame;
  ++frame_number_;
  bound_ = -1;
}

const MeshUniforms& MeshPrograms::use(unsigned features) {
  auto& v = variants_[features & 63u];
  if (!v) {
    v = std::make_unique<Variant>();
    v->program =
        link_program(gl_, "mesh.vert", vertex_, "mesh.frag", with_defines(fragment_, features));
    const auto at = [&](const char* name) {
      return gl_.GetUniformLocation(v->program.get(), name);
    };
    v->u = {at("u_model"),   at("u_normal_matrix"), at("u_view_projection"), at("u_color"),
            at("u_sectors"), at("u_palette_size"),  at("u_palette"),         at("u_light"),
            at("u_eye"),     at("u_material"),      at("u_shadow_apex"),     at("u_shadow_base"),
            at("u_shadow"),  at("u_sweep"),         at("u_period"),          at("u_cum"),
            at("u_cum2")};
  }
  if (bound_ != static_cast<int>(features)) {
    gl_.UseProgram(v->program.get());
    bound_ = static_cast<int>(features);
  }
  if (v->frame != frame_number_) {
    const auto& f = frame_;
    const auto& u = v->u;
    gl_.UniformMatrix4fv(u.view_projection, 1, GL_FALSE, glm::value_ptr(f.view_projection));
    gl_.Uniform3f(u.light, f.light.x, f.light.y, f.light.z);
    gl_.Uniform4f(u.eye, f.eye.x, f.eye.y, f.eye.z, f.eye.w);
    gl_.Uniform4f(u.material, f.material.x, f.material.y, f.material.z, f.material.w);
    gl_.Uniform3f(u.shadow_apex, f.shadow_apex.x, f.shadow_apex.y, f.shadow_apex.z);
    gl_.Uniform3f(u.shadow_base, f.shadow_base.x, f.shadow_base.y, f.shadow_base.z);
    gl_.Uniform2f(u.shadow, f.shadow.x, f.shadow.y);
    v->frame = frame_number_;
  }
  return v->u;
}

}  // namespace toptrace::render
