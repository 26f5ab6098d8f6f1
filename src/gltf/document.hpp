#pragma once
// A glTF 2.0 document being assembled on tinygltf's model: one binary buffer that accessors are
// appended to, materials made once per colour and kind, nodes under a parent. Internal to the
// gltf layer (tinygltf stays out of every other header).
#include <tiny_gltf.h>

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "util/color.hpp"

namespace toptrace::gltf {

enum class Shading {
  Lit,    // metallic-roughness PBR, not metallic: shaded as the renderer's Blinn–Phong is
  Unlit,  // KHR_materials_unlit: the colour as given (lines, the ground)
};

class Document {
 public:
  explicit Document(const std::string& generator);

  // An accessor over `data` (count × components floats) appended to the buffer; `target` is
  // the bufferView's target (0 for animation data). With `bounds`, min and max per component
  // (required of positions and of animation times).
  int add_floats(std::span<const float> data, int components, int target, bool bounds);
  // Triangle or line indices, as unsigned short where they fit, else unsigned int.
  int add_indices(std::span<const std::uint32_t> indices);
  // RGBA8 per vertex as a normalized unsigned byte VEC4 (COLOR_0).
  int add_colors(std::span<const std::uint8_t> rgba);

  // The material of this colour (straight alpha, as the renderer's colours) and shading, made
  // on first use. It blends where alpha is below 1 or `blend` says so (translucent vertex
  // colours).
  int material(const Color& color, Shading shading, bool blend = false);

  // Appends a node under `parent` (-1: a root of the scene); returns its index.
  int add_node(tinygltf::Node node, int parent);
  int add_mesh(tinygltf::Mesh mesh);

  tinygltf::Model& model() { return model_; }
  // The GLB file: header, JSON chunk, BIN chunk.
  std::vector<std::uint8_t> glb();

 private:
  int add_view(std::span<const std::uint8_t> bytes, int target);
  int add_accessor(tinygltf::Accessor accessor);
  void use_extension(const std::string& name);

  tinygltf::Model model_;
  std::map<std::tuple<float, float, float, float, Shading, bool>, int> materials_;
};

// The renderer writes its colours to the image unchanged, so they are what the eye sees:
// sRGB-encoded. glTF colour factors and vertex colours are linear.
Color linear_from_srgb(const Color& c);

}  // namespace toptrace::gltf
