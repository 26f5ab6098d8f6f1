#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "options/checks.hpp"
#include "options/limits.hpp"
#include "render/chart_overlay.hpp"
#include "render/gl_context.hpp"
#include "render/gl_objects.hpp"
#include "render/label_overlay.hpp"
#include "render/line_packing.hpp"
#include "render/mesh_programs.hpp"
#include "render/render_targets.hpp"
#include "render/screen_rects.hpp"
#include "render/sector_blur.hpp"
#include "render/shader_source.hpp"
#include "util/angles.hpp"
#include "util/error.hpp"
#include "viz/shape_transforms.hpp"
#include "viz/unit_meshes.hpp"

namespace toptrace::render {

namespace {

// The renderer's own guard (the scene reader and the command line check the same first).
void require_valid(const options::RenderOptions& o) {
  if (const options::Problem p = options::check_image_size(o.width, o.height))
    throw InputError("image size: " + *p);
  if (const options::Problem p = options::check_msaa(o.msaa)) throw InputError("msaa: " + *p);
}

constexpr int kMaxPalette = 8;  // u_palette[8] in mesh.frag
static_assert(kMaxPalette >= options::kMaxConeColors, "mesh.frag holds every sector colour");
using Clock = std::chrono::steady_clock;
constexpr double kCoarseBelowPx = 64.0;  // meshes smaller on screen use the coarse tessellation
constexpr double kThinningPx = 1.5;      // line points closer on screen than this are dropped
// Largest multisampled tile, and the multisampled buffer that batches of them share: at most
// 1024² × 4 samples × 8 bytes = 32 MB at 4× (at 4K the default figure's cone takes 4 tiles of
// ~350², and all its tiles one batch), sized by what a frame needs.
constexpr int kMaxTilePx = 512;
constexpr int kAtlasPx = 1024;
constexpr int kTileAlignPx = 2;  // tiles at even places: each 2×2 quad the same as in the image

GLint uniform(const GlApi& gl, const GlProgram& p, const char* name) {
  return gl.GetUniformLocation(p.get(), name);
}

const void* byte_offset(std::size_t bytes) {
  return reinterpret_cast<const void*>(bytes);
}

}  // namespace

struct Renderer::Impl {
  // (A member type, not one of the anonymous namespace: Impl has external linkage, and in a
  // unity batch this file is not the main file, so GCC warns -Wsubobject-linkage.)
  struct LineUniforms {
    GLint view_projection, viewport, half_width, dim_back, back_alpha, eye;
  };

  options::RenderOptions options;
  std::unique_ptr<GlContext> context;  // first member: destroyed last
  GlApi gl;
  std::unique_ptr<MeshPrograms> mesh_programs;
  GlProgram line_program;
  LineUniforms lu{};
  viz::UnitMeshes meshes;
  GlVertexArray mesh_vao, line_vao;
  GlBuffer mesh_vertices, mesh_indices, line_vertices;
  std::size_t line_capacity = 0;  // records the line buffer holds
  std::unique_ptr<RenderTargets> targets;
  std::vector<PixelRect> tiles;  // the multisampled tiles of this frame
  std::vector<int> tile_owner;   // the mesh rectangle each tile belongs to
  std::vector<LineVertex> line_records;
  std::vector<viz::MeshInstance> opaque, translucent, backdrops;
  std::vector<viz::Detail> opaque_detail;
  std::vector<viz::Polyline> shafts;
  std::vector<LineDraw> line_draws;
  LabelOverlay labels;
  ChartOverlay charts;
  FrameTimings timings;

  explicit Impl(const options::RenderOptions& o) : options(o) {
    require_valid(o);
    context = make_context(o.backend);
    gl = GlApi::load([this](const char* name) { return context->get_proc(name); });
    build_programs();
    upload_meshes();
    setup_lines();
    targets = std::make_unique<RenderTargets>(gl, o.width, o.height, o.msaa);
  }

  ~Impl() {
    // GL names belong to this context: make it current before they are deleted.
    try {
      context->make_current();
    } catch (const std::exception&) {
    }
    targets.reset();
  }

  void build_programs() {
    const auto& dir = options.shader_dir;
    mesh_programs = std::make_unique<MeshPrograms>(gl, shader_source("mesh.vert", dir),
                                                   shader_source("mesh.frag", dir));
    // The variants every default figure uses, built now rather than in the first frame.
    for (unsigned f : {0u + kLit, kLit | kSectors}) mesh_programs->use(f);
    line_program = link_program(gl, "line.vert", shader_source("line.vert", dir), "line.frag",
                                shader_source("line.frag", dir));
    const auto& l = line_program;
    lu = {uniform(gl, l, "u_view_projection"), uniform(gl, l, "u_viewport"),
          uniform(gl, l, "u_half_width"),      uniform(gl, l, "u_dim_back"),
          uniform(gl, l, "u_back_alpha"),      uniform(gl, l, "u_eye")};
  }

  void upload_meshes() {
    meshes = viz::build_unit_meshes();
    mesh_vao = GlVertexArray(gl);
    mesh_vertices = GlBuffer(gl);
    mesh_indices = GlBuffer(gl);
    gl.BindVertexArray(mesh_vao.get());
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh_vertices.get());
    gl.BufferData(GL_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(meshes.vertices.size() * sizeof(viz::MeshVertex)),
                  meshes.vertices.data(), GL_STATIC_DRAW);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_indices.get());
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(meshes.indices.size() * sizeof(std::uint32_t)),
                  meshes.indices.data(), GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(viz::MeshVertex),
                           byte_offset(offsetof(viz::MeshVertex, position)));
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(viz::MeshVertex),
                           byte_offset(offsetof(viz::MeshVertex, normal)));
    gl.BindVertexArray(0);
  }

  void setup_lines() {
    line_vao = GlVertexArray(gl);
    line_vertices = GlBuffer(gl);
    gl.BindVertexArray(line_vao.get());
    gl.BindBuffer(GL_ARRAY_BUFFER, line_vertices.get());
    line_capacity = 4096;
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(line_capacity * sizeof(LineVertex)),
                  nullptr, GL_STREAM_DRAW);
    // prev = r[i], cur = r[i + 2], next = r[i + 4] (see line_packing.hpp).
    constexpr std::size_t s = sizeof(LineVertex);
    const auto position = [&](GLuint location, std::size_t record) {
      gl.EnableVertexAttribArray(location);
      gl.VertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, s,
                             byte_offset(record * s + offsetof(LineVertex, position)));
    };
    position(0, 0);
    position(1, 2);
    position(2, 4);
    gl.EnableVertexAttribArray(3);
    gl.VertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, s,
                           byte_offset(2 * s + offsetof(LineVertex, color)));
    gl.EnableVertexAttribArray(4);
    gl.VertexAttribPointer(4, 1, GL_FLOAT, GL_FALSE, s,
                           byte_offset(2 * s + offsetof(LineVertex, side)));
    gl.BindVertexArray(0);
  }

  // The sweep in sectors a mesh is blurred over; 0 when it is drawn as an instant.
  static double sweep_sectors(const viz::MeshInstance& m) {
    if (m.sectors <= 0 || m.sector_colors.empty()) return 0;
    const double d = m.sector_sweep_rad * m.sectors / kRadPerRev;
    return d >= kMinSweepSectors ? d : 0;
  }

  static unsigned features_of(const viz::MeshInstance& m, bool translucent, bool edge) {
    unsigned f = edge ? kEdge : 0u;
    if (m.lit) f |= kLit;
    if (m.sectors > 0 && !m.sector_colors.empty()) f |= kSectors;
    if (sweep_sectors(m) > 0) f |= kBlur;
    if (m.receives_shadow) f |= kShadow;
    if (translucent && m.rim) f |= kRim;
    return f;
  }

  void draw_mesh(const viz::MeshInstance& m, viz::Detail detail, bool translucent = false,
                 bool edge = false) {
    const MeshUniforms& u = mesh_programs->use(features_of(m, translucent, edge));
    const glm::mat4 model(m.transform);
    const glm::mat3 normal_matrix(glm::transpose(glm::inverse(glm::dmat3(m.transform))));
    gl.UniformMatrix4fv(u.model, 1, GL_FALSE, glm::value_ptr(model));
    gl.UniformMatrix3fv(u.normal_matrix, 1, GL_FALSE, glm::value_ptr(normal_matrix));
    gl.Uniform4f(u.color, m.color.r, m.color.g, m.color.b, m.color.a);
    if (m.sectors > 0 && !m.sector_colors.empty()) {
      const int palette_size = std::min<int>(kMaxPalette, static_cast<int>(m.sector_colors.size()));
      gl.Uniform1i(u.sectors, m.sectors);
      gl.Uniform1i(u.palette_size, palette_size);
      gl.Uniform4fv(u.palette, palette_size, glm::value_ptr(m.sector_colors.front()));
      if (sweep_sectors(m) > 0) {
        const SectorBlur b =
            sector_blur(m.sector_colors, kMaxPalette, m.sectors, m.sector_sweep_rad);
        gl.Uniform1f(u.sweep, b.sweep_sectors);
        gl.Uniform1i(u.period, b.period);
        gl.Uniform4fv(u.cum, static_cast<GLsizei>(b.cum.size()), glm::value_ptr(b.cum.front()));
        gl.Uniform4fv(u.cum2, static_cast<GLsizei>(b.cum2.size()), glm::value_ptr(b.cum2.front()));
      }
    }
    const viz::MeshRange& r = meshes.range(m.shape, detail);
    gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(r.index_count), GL_UNSIGNED_INT,
                    byte_offset(r.first_index * sizeof(std::uint32_t)));
  }

  // Per-frame uniforms and vertex array for the mesh passes.
  void begin_meshes(const viz::FrameScene& scene, const glm::mat4& view_projection,
                    const glm::vec4& eye) {
    const glm::dmat3 view_rotation(scene.camera.view());
    const auto& sh = scene.shadow;
    MeshFrameUniforms f;
    f.view_projection = view_projection;
    f.light = glm::vec3(glm::normalize(glm::transpose(view_rotation) * scene.light.direction));
    f.eye = eye;
    f.material = glm::vec4(scene.light.ambient, scene.light.diffuse, scene.light.specular,
                           scene.light.shininess);
    f.shadow_apex = glm::vec3(sh.apex);
    f.shadow_base = glm::vec3(sh.base);
    f.shadow = glm::vec2(sh.base_radius, sh.enabled ? sh.strength : 0.0);
    mesh_programs->begin_frame(f);
    gl.BindVertexArray(mesh_vao.get());
  }

  // The opaque meshes, or only those owned by rectangle `only` (−1: all).
  void draw_opaque(const std::vector<int>* owner = nullptr, int only = -1) {
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    for (std::size_t i = 0; i < opaque.size(); ++i) {
      if (owner && (*owner)[i] != only) continue;
      const auto& m = opaque[i];
      // The disk is single-sided geometry seen from either side; closed shapes cull back faces.
      if (m.shape == viz::Shape::Disk)
        gl.Disable(GL_CULL_FACE);
      else
        gl.Enable(GL_CULL_FACE);
      draw_mesh(m, opaque_detail[i]);
    }
    gl.Disable(GL_CULL_FACE);
  }

  // Opaque meshes. With MSAA they are drawn multisampled only inside their screen rectangles and
  // resolved into the single-sample buffer, then drawn once more there into depth alone, so the
  // lines drawn later are hidden behind them. Everything else is single-sample: lines carry
  // their own coverage anti-aliasing, and clearing and resolving a whole multisampled image is
  // what made llvmpipe slow (see bench/render).
  // Opaque disks (the ground): their rim is anti-aliased in the shader, so they need no
  // multisampling of their own, which would cover a large part of the image.
  void draw_backdrops() {
    if (backdrops.empty()) return;
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Enable(GL_BLEND);
    gl.Disable(GL_CULL_FACE);
    for (const auto& m : backdrops) draw_mesh(m, viz::Detail::Fine, false, true);
    gl.Disable(GL_BLEND);
  }

  // One tile's resolve blit; timed on its own (between two waits) when measuring phases.
  void resolve(const PixelRect& tile, TilePlace at) {
    if (!options.measure_phases) return targets->resolve_tile(tile, at);
    gl.Finish();
    const auto t0 = Clock::now();
    targets->resolve_tile(tile, at);
    gl.Finish();
    timings.resolve_ms += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  }

  void draw_opaque_meshes(const glm::dmat4& view_projection) {
    draw_backdrops();
    if (opaque.empty()) return;
    if (!targets->multisampled()) {
      draw_opaque();
      return;
    }
    const auto [rects, owner] = mesh_rects(opaque, view_projection, options.width, options.height);
    tiles.clear();
    tile_owner.clear();
    for (std::size_t i = 0; i < rects.size(); ++i)
      for (const auto& t : split_rect(rects[i], kMaxTilePx, kMaxTilePx)) {
        tiles.push_back(t);
        tile_owner.push_back(static_cast<int>(i));
      }
    const TileAtlas atlas = pack_tiles(tiles, kAtlasPx, kAtlasPx, kTileAlignPx);
    for (const TileBatch& batch : atlas.batches) {
      targets->reserve_tile(batch.width, batch.height);
      targets->begin_batch();
      const std::size_t end = batch.first + batch.count;
      for (std::size_t k = batch.first; k < end; ++k) {
        targets->begin_tile(tiles[k], atlas.places[k]);
        draw_backdrops();  // the resolve replaces the tile: it must hold them too
        draw_opaque(&owner, tile_owner[k]);
      }
      for (std::size_t k = batch.first; k < end; ++k) resolve(tiles[k], atlas.places[k]);
    }
    targets->bind_single();
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    draw_opaque();
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }

  void draw_translucent_meshes() {
    if (translucent.empty()) return;
    gl.Enable(GL_DEPTH_TEST);
    gl.Enable(GL_BLEND);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_CULL_FACE);
    // Front faces once, alpha rising toward the silhouette: the shell's shape at half the cost
    // of drawing its inside too (blending is what llvmpipe pays most for here).
    gl.CullFace(GL_BACK);
    for (const auto& m : translucent) draw_mesh(m, viz::Detail::Fine, true);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_CULL_FACE);
  }

  void sort_meshes(const viz::FrameScene& scene, const glm::dmat4& view_projection) {
    opaque.clear();
    opaque_detail.clear();
    backdrops.clear();
    translucent.clear();
    shafts.clear();
    const auto sort = [&](const viz::MeshInstance& m) {
      if (m.color.a < 1.0f)
        translucent.push_back(m);
      else if (m.shape == viz::Shape::Disk)
        backdrops.push_back(m);
      else
        opaque.push_back(m);
    };
    for (const auto& m : scene.meshes) sort(m);
    for (const auto& a : scene.arrows) {
      for (auto& m : viz::arrow_meshes(a)) sort(m);
      if (auto shaft = viz::arrow_shaft(a); !shaft.points.empty())
        shafts.push_back(std::move(shaft));
    }
    for (const auto& m : opaque) {
      const double extent = screen_extent_px(m, view_projection, options.width, options.height);
      opaque_detail.push_back(extent < kCoarseBelowPx ? viz::Detail::Coarse : viz::Detail::Fine);
    }
  }

  void draw_lines(const viz::FrameScene& scene, const glm::dmat4& vp_d, const glm::vec4& eye) {
    // Arrow shafts first: the grid and the trace, the subject of the figure, go over them.
    line_records.clear();
    line_draws.clear();
    append_lines(shafts, line_records, line_draws);
    const Thinning thinning{vp_d, options.width, options.height, kThinningPx};
    append_lines(scene.lines, line_records, line_draws, &thinning);
    const glm::mat4 view_projection(vp_d);
    if (line_draws.empty()) return;
    gl.BindVertexArray(line_vao.get());
    gl.BindBuffer(GL_ARRAY_BUFFER, line_vertices.get());
    if (line_records.size() > line_capacity) {
      while (line_capacity < line_records.size()) line_capacity *= 2;
      gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(line_capacity * sizeof(LineVertex)),
                    nullptr, GL_STREAM_DRAW);
    }
    gl.BufferSubData(GL_ARRAY_BUFFER, 0,
                     static_cast<GLsizeiptr>(line_records.size() * sizeof(LineVertex)),
                     line_records.data());
    gl.UseProgram(line_program.get());
    gl.UniformMatrix4fv(lu.view_projection, 1, GL_FALSE, glm::value_ptr(view_projection));
    gl.Uniform2f(lu.viewport, static_cast<float>(options.width),
                 static_cast<float>(options.height));
    gl.Uniform1f(lu.back_alpha, scene.back_alpha);
    gl.Uniform4f(lu.eye, eye.x, eye.y, eye.z, eye.w);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_BLEND);
    for (const auto& d : line_draws) {
      gl.Uniform1f(lu.half_width, d.half_width_px);
      gl.Uniform1i(lu.dim_back, d.dim_back ? 1 : 0);
      gl.DrawArrays(GL_TRIANGLE_STRIP, d.first, d.vertex_count);
    }
    gl.DepthMask(GL_TRUE);
  }

  // Seconds since the last mark into `slot` (ms); waits for the GL work when measuring phases.
  void mark(double& slot, Clock::time_point& since) {
    if (!options.measure_phases) return;
    gl.Finish();
    const auto now = Clock::now();
    slot = std::chrono::duration<double, std::milli>(now - since).count();
    since = now;
  }

  void render_into(const viz::FrameScene& scene, Image& image) {
    auto since = Clock::now();
    timings = {};
    context->make_current();
    const glm::dmat4 vp_d = scene.camera.view_projection(options.width, options.height);
    sort_meshes(scene, vp_d);
    targets->bind_single();
    // See-through: clear to (0, 0, 0, 0) so that blending leaves premultiplied colour.
    const Color bg = options.transparent ? Color(0.0f) : scene.background;
    gl.ClearColor(bg.r, bg.g, bg.b, options.transparent ? 0.0f : 1.0f);
    gl.ClearDepth(1.0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // Colour blends straight alpha; destination alpha accumulates coverage ("over"), so with a
    // transparent clear the buffer holds premultiplied colour (undone on read-back).
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    mark(timings.clear_ms, since);

    const glm::mat4 view_projection(vp_d);
    const auto& cam = scene.camera;
    const glm::vec4 eye = cam.orthographic
                              ? glm::vec4(glm::vec3(glm::normalize(cam.eye - cam.target)), 0.0f)
                              : glm::vec4(glm::vec3(cam.eye), 1.0f);
    begin_meshes(scene, view_projection, eye);
    draw_opaque_meshes(vp_d);
    draw_translucent_meshes();
    mark(timings.meshes_ms, since);
    timings.meshes_ms -= timings.resolve_ms;
    draw_lines(scene, vp_d, eye);
    gl.BindVertexArray(0);
    mark(timings.lines_ms, since);

    const bool top_down = targets->read_back(image);
    mark(timings.read_ms, since);
    if (!top_down) flip(image);
    if (options.transparent) unpremultiply(image);
    mark(timings.copy_ms, since);
    if (options.labels) labels.draw_labels(image, scene, !options.transparent);
    // An inset chart is a picture, not a label: drawn without labels too.
    charts.draw(image, scene);
    if (options.labels) labels.draw_screen_texts(image, scene);
    mark(timings.labels_ms, since);
    if (const GLenum error = gl.GetError(); error != GL_NO_ERROR)
      throw RuntimeError("OpenGL error " + std::to_string(error) + " while rendering a frame");
  }

  // GL's rows are bottom-up: swapped in place, so no second full-size buffer is needed.
  static void flip(Image& image) {
    const std::size_t row = static_cast<std::size_t>(image.width) * 4;
    std::uint8_t* const data = image.rgba.data();
    for (int y = 0, z = image.height - 1; y < z; ++y, --z)
      std::swap_ranges(data + static_cast<std::size_t>(y) * row,
                       data + static_cast<std::size_t>(y + 1) * row,
                       data + static_cast<std::size_t>(z) * row);
  }

  static void unpremultiply(Image& image) {
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
      std::uint8_t* p = image.rgba.data() + i;
      const unsigned a = p[3];
      if (a == 0 || a == 255) continue;
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<std::uint8_t>(std::min(255u, (p[c] * 255u + a / 2) / a));
    }
  }
};

Renderer::Renderer(const options::RenderOptions& options)
    : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

Image Renderer::render(const viz::FrameScene& scene) {
  Image image;
  impl_->render_into(scene, image);
  return image;
}

void Renderer::render_into(const viz::FrameScene& scene, Image& image) {
  impl_->render_into(scene, image);
}

std::vector<float> Renderer::last_depth() const {
  impl_->context->make_current();
  std::vector<float> depth;
  impl_->targets->read_depth(depth);
  return depth;
}

const options::RenderOptions& Renderer::options() const {
  return impl_->options;
}

const FrameTimings& Renderer::last_timings() const {
  return impl_->timings;
}

std::string Renderer::description() const {
  impl_->context->make_current();
  const auto text = [&](GLenum what) {
    const GLubyte* s = impl_->gl.GetString(what);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return impl_->context->description() + ": " + text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
}

std::uint64_t renderer_memory_bytes(const options::RenderOptions& o) {
  const double pixels = static_cast<double>(o.width) * o.height;
  const double tile = static_cast<double>(std::min(o.width, kAtlasPx)) *
                      std::min(o.height, kAtlasPx) * (o.msaa > 1 ? o.msaa : 0) * 8;
  return static_cast<std::uint64_t>(12 * pixels + tile);
}

}  // namespace toptrace::render
