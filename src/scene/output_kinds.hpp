#pragma once
// The output kinds a render writes ([[output]] kind = "...", render's --png, --mp4, --frames and
// --gltf), and what the scene layer knows of each: its name, what its path names (a file ending
// in its extension, or a folder), the [[output]] keys it takes, how many a scene may have and
// what it shows of the motion. How each is written and what memory that needs is its writer in
// src/pipeline (pipeline/output_writers.hpp), in one table indexed by OutputDef::Kind and checked
// against this one at compile time. How to add a kind: docs/style.md, "Add an output kind".
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "scene/render_settings.hpp"

namespace toptrace::scene {

struct Scene;

// What an output shows of the motion, in the order a render writes them: stills first, then the
// files of the whole motion, then the animation's frames (drawn once for all of its outputs).
enum class OutputShows {
  Instant,  // one time, `at` (or --at): the render simulates to it
  Motion,   // the motion over the animation's span, in one file
  Frames,   // the frames of the scene's one animation (its span)
};

struct OutputKindSpec {
  OutputDef::Kind kind;
  std::string_view name;  // kind = "..."
  // The file's extension, ".png"; empty: the path names a folder.
  std::string_view extension;
  // The words after "expected " when a path does not name what the kind writes.
  std::string_view expected_path;
  std::span<const std::string_view> keys;  // the [[output]] keys it takes beyond kind and path
  // Empty: any number per scene; else at most one, and the words after "expected " refusing a
  // second one.
  std::string_view at_most_one;
  OutputShows shows;
};
inline constexpr std::size_t kOutputKindCount = 4;

inline constexpr std::array<std::string_view, 3> kPngOutputKeys = {"at", "size", "shutter"};
inline constexpr std::array<std::string_view, 1> kAnimationOutputKeys = {"size"};

inline constexpr std::string_view kOneAnimationPerScene =
    "expected at most one mp4 and one frames output per scene (they show the same animation)";

// The table: one row per kind, in the order of OutputDef::Kind (add a kind here, and its writer
// in pipeline/output_writers.cpp).
inline constexpr std::array<OutputKindSpec, kOutputKindCount> kOutputKinds = {{
    {OutputDef::Kind::Png, "png", ".png", "a file name ending in .png", kPngOutputKeys, "",
     OutputShows::Instant},
    {OutputDef::Kind::Mp4, "mp4", ".mp4", "a file name ending in .mp4", kAnimationOutputKeys,
     kOneAnimationPerScene, OutputShows::Frames},
    {OutputDef::Kind::Frames, "frames", "",
     "a folder name inside the output folder (the frames are written in it as frame_00000.png, "
     "...)",
     kAnimationOutputKeys, kOneAnimationPerScene, OutputShows::Frames},
    {OutputDef::Kind::Gltf,
     "gltf",
     ".glb",
     "a file name ending in .glb (binary glTF 2.0)",
     {},
     "expected at most one gltf output per scene (it holds the whole motion)",
     OutputShows::Motion},
}};

constexpr bool output_kinds_follow_the_enum() {
  for (std::size_t i = 0; i < kOutputKinds.size(); ++i)
    if (static_cast<std::size_t>(kOutputKinds[i].kind) != i) return false;
  return true;
}
static_assert(output_kinds_follow_the_enum(), "kOutputKinds[i] must describe OutputDef::Kind i");

// Every kind, indexed by OutputDef::Kind.
std::span<const OutputKindSpec> output_kind_specs();
const OutputKindSpec& output_kind_spec(OutputDef::Kind kind);

// "\"png\", \"mp4\", \"frames\" or \"gltf\"": the kinds that take the [[output]] key `key`
// (empty: every kind), for messages.
std::string output_kind_names(std::string_view key = {});

// The [[output]] keys some kind takes beyond kind and path, in the order a table is checked, each
// with why the other kinds do not take it.
struct OutputKey {
  std::string_view name;
  std::string_view elsewhere;  // "a glTF file has no image size"
};
std::span<const OutputKey> output_keys();

// Nothing when `path` (as written, lexically normal) names what `kind` writes; else what was
// expected: "expected a file name ending in .glb (binary glTF 2.0)". The one rule of [[output]]
// paths and of the command-line flags that name outputs.
std::optional<std::string> output_path_problem(OutputDef::Kind kind,
                                               const std::filesystem::path& path);

// The last simulated time an output shows: `at` for an instant, the animation's span otherwise.
double output_end_time(const Scene& scene, const OutputDef& output);

}  // namespace toptrace::scene
