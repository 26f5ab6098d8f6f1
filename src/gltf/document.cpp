#include "gltf/document.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "util/error.hpp"

namespace toptrace::gltf {
namespace {

constexpr const char* kUnlit = "KHR_materials_unlit";

// A broken promise of this file's own callers, not of the user's input.
void check(bool condition, const char* message) {
  if (!condition) throw RuntimeError(message);
}

template <typename T>
std::span<const std::uint8_t> bytes_of(std::span<const T> values) {
  return {reinterpret_cast<const std::uint8_t*>(values.data()), values.size_bytes()};
}

float linear_channel(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

Color linear_from_srgb(const Color& c) {
  return {linear_channel(c.r), linear_channel(c.g), linear_channel(c.b), c.a};
}

Document::Document(const std::string& generator) {
  model_.asset.version = "2.0";
  model_.asset.generator = generator;
  model_.buffers.emplace_back();
  model_.scenes.emplace_back();
  model_.defaultScene = 0;
}

int Document::add_view(std::span<const std::uint8_t> bytes, int target) {
  std::vector<unsigned char>& data = model_.buffers.front().data;
  data.resize((data.size() + 3) / 4 * 4, 0);  // every view starts 4-byte aligned
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = bytes.size();
  view.target = target;
  data.insert(data.end(), bytes.begin(), bytes.end());
  model_.bufferViews.push_back(std::move(view));
  return static_cast<int>(model_.bufferViews.size() - 1);
}

int Document::add_accessor(tinygltf::Accessor accessor) {
  model_.accessors.push_back(std::move(accessor));
  return static_cast<int>(model_.accessors.size() - 1);
}

int Document::add_floats(std::span<const float> data, int components, int target, bool bounds) {
  check(components >= 1 && components <= 4 && !data.empty() && data.size() % components == 0,
        "glTF: a float accessor needs whole elements");
  tinygltf::Accessor a;
  a.bufferView = add_view(bytes_of(data), target);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.count = data.size() / components;
  a.type = components == 1   ? TINYGLTF_TYPE_SCALAR
           : components == 2 ? TINYGLTF_TYPE_VEC2
           : components == 3 ? TINYGLTF_TYPE_VEC3
                             : TINYGLTF_TYPE_VEC4;
  if (bounds) {
    a.minValues.assign(components, std::numeric_limits<double>::infinity());
    a.maxValues.assign(components, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < data.size(); ++i) {
      const std::size_t c = i % components;
      a.minValues[c] = std::min(a.minValues[c], static_cast<double>(data[i]));
      a.maxValues[c] = std::max(a.maxValues[c], static_cast<double>(data[i]));
    }
  }
  return add_accessor(std::move(a));
}

int Document::add_indices(std::span<const std::uint32_t> indices) {
  check(!indices.empty(), "glTF: an index accessor needs indices");
  const std::uint32_t largest = *std::max_element(indices.begin(), indices.end());
  tinygltf::Accessor a;
  a.count = indices.size();
  a.type = TINYGLTF_TYPE_SCALAR;
  if (largest < std::numeric_limits<std::uint16_t>::max()) {  // 65535 is primitive restart
    std::vector<std::uint16_t> shorts(indices.begin(), indices.end());
    a.bufferView = add_view(bytes_of(std::span<const std::uint16_t>(shorts)),
                            TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  } else {
    a.bufferView = add_view(bytes_of(indices), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  }
  return add_accessor(std::move(a));
}

int Document::add_colors(std::span<const std::uint8_t> rgba) {
  check(!rgba.empty() && rgba.size() % 4 == 0, "glTF: vertex colours are RGBA8");
  tinygltf::Accessor a;
  a.bufferView = add_view(rgba, TINYGLTF_TARGET_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  a.normalized = true;
  a.count = rgba.size() / 4;
  a.type = TINYGLTF_TYPE_VEC4;
  return add_accessor(std::move(a));
}

void Document::use_extension(const std::string& name) {
  if (std::find(model_.extensionsUsed.begin(), model_.extensionsUsed.end(), name) ==
      model_.extensionsUsed.end())
    model_.extensionsUsed.push_back(name);
}

int Document::material(const Color& color, Shading shading, bool blend) {
  blend = blend || color.a < 1.0f;
  const auto key = std::tuple(color.r, color.g, color.b, color.a, shading, blend);
  if (const auto it = materials_.find(key); it != materials_.end()) return it->second;
  const Color linear = linear_from_srgb(color);
  tinygltf::Material m;
  m.pbrMetallicRoughness.baseColorFactor = {linear.r, linear.g, linear.b, linear.a};
  m.pbrMetallicRoughness.metallicFactor = 0.0;
  m.pbrMetallicRoughness.roughnessFactor = 0.6;
  if (blend) m.alphaMode = "BLEND";
  if (shading == Shading::Unlit) {
    m.extensions[kUnlit] = tinygltf::Value(tinygltf::Value::Object());
    use_extension(kUnlit);
  }
  const auto hex = [](float c) {
    return static_cast<unsigned>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255));
  };
  char name[32];
  std::snprintf(name, sizeof name, "#%02x%02x%02x%02x%s", hex(color.r), hex(color.g), hex(color.b),
                hex(color.a), shading == Shading::Unlit ? " unlit" : "");
  m.name = name;
  model_.materials.push_back(std::move(m));
  return materials_[key] = static_cast<int>(model_.materials.size() - 1);
}

int Document::add_mesh(tinygltf::Mesh mesh) {
  model_.meshes.push_back(std::move(mesh));
  return static_cast<int>(model_.meshes.size() - 1);
}

int Document::add_node(tinygltf::Node node, int parent) {
  model_.nodes.push_back(std::move(node));
  const int index = static_cast<int>(model_.nodes.size() - 1);
  if (parent < 0)
    model_.scenes.front().nodes.push_back(index);
  else
    model_.nodes[static_cast<std::size_t>(parent)].children.push_back(index);
  return index;
}

std::vector<std::uint8_t> Document::glb() {
  std::ostringstream out(std::ios::binary);
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model_, out, false, true) || !out)
    throw RuntimeError("glTF: tinygltf could not write the model");
  const std::string bytes = std::move(out).str();
  return {bytes.begin(), bytes.end()};
}

}  // namespace toptrace::gltf
