#include "scene/output_kinds.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "scene/scene.hpp"
#include "scene/scene_motion.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<OutputKey, 3> kOutputKeyReasons = {{
    {"at", "a video shows [animation].duration"},
    {"shutter", "an animation's is [animation].shutter"},
    {"size", "a glTF file has no image size"},
}};

// A folder's name that reads as a still's or a video's file is refused.
constexpr std::array<std::string_view, 2> kNotFolderExtensions = {".png", ".mp4"};

}  // namespace

std::span<const OutputKindSpec> output_kind_specs() {
  return kOutputKinds;
}

const OutputKindSpec& output_kind_spec(OutputDef::Kind kind) {
  return kOutputKinds.at(static_cast<std::size_t>(kind));
}

std::string output_kind_names(std::string_view key) {
  std::vector<std::string_view> names;
  for (const OutputKindSpec& k : kOutputKinds)
    if (key.empty() || std::find(k.keys.begin(), k.keys.end(), key) != k.keys.end())
      names.push_back(k.name);
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) list += i + 1 == names.size() ? " or " : ", ";
    ((list += '"') += names[i]) += '"';
  }
  return list;
}

std::span<const OutputKey> output_keys() {
  return kOutputKeyReasons;
}

std::optional<std::string> output_path_problem(OutputDef::Kind kind,
                                               const std::filesystem::path& path) {
  const OutputKindSpec& spec = output_kind_spec(kind);
  const std::string extension = path.extension().string();
  const bool names_it = spec.extension.empty()
                            ? !(path.empty() || path == "." ||
                                std::find(kNotFolderExtensions.begin(), kNotFolderExtensions.end(),
                                          extension) != kNotFolderExtensions.end())
                            : extension == spec.extension;
  if (names_it) return std::nullopt;
  return "expected " + std::string(spec.expected_path);
}

double output_end_time(const Scene& scene, const OutputDef& output) {
  return output_kind_spec(output.kind).shows == OutputShows::Instant ? output.at
                                                                     : animation_span(scene);
}

}  // namespace toptrace::scene
