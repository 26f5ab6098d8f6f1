// [[output]]: the files a render writes, in order, each relative to the output folder.
#include <array>
#include <set>
#include <string>
#include <utility>

#include "scene/output_path.hpp"
#include "scene/sections.hpp"
#include "scene/value_readers.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 5> kOutputKeys = {"kind", "path", "at", "size", "shutter"};
constexpr std::array<std::string_view, 4> kKindNames = {"png", "mp4", "frames", "gltf"};
constexpr std::array kKinds = {OutputDef::Kind::Png, OutputDef::Kind::Mp4, OutputDef::Kind::Frames,
                               OutputDef::Kind::Gltf};

// The path as written, refused unless it stays inside the output folder and names what the
// kind writes: a .png file, a .mp4 file, a folder for the frames, or a .glb file.
std::filesystem::path read_path(const TableReader& t, OutputDef::Kind kind,
                                std::string_view kind_name) {
  const std::string text = t.required_string("path");
  resolve_output_path(".", text, t.where("path"));  // refuses "", absolute paths and ".."
  const std::filesystem::path path = std::filesystem::path(text).lexically_normal();
  const std::string extension = path.extension().string();
  const std::string found = "found \"" + text + "\" for kind = \"" + std::string(kind_name) + "\"";
  if (kind == OutputDef::Kind::Png && extension != ".png")
    t.fail("path", found + ", expected a file name ending in .png");
  if (kind == OutputDef::Kind::Mp4 && extension != ".mp4")
    t.fail("path", found + ", expected a file name ending in .mp4");
  if (kind == OutputDef::Kind::Gltf && extension != ".glb")
    t.fail("path", found + ", expected a file name ending in .glb (binary glTF 2.0)");
  if (kind == OutputDef::Kind::Frames &&
      (extension == ".png" || extension == ".mp4" || path == "." || path.empty()))
    t.fail("path", found +
                       ", expected a folder name inside the output folder (the frames are "
                       "written in it as frame_00000.png, ...)");
  return path;
}

OutputDef read_output(const TableReader& t, double duration) {
  t.refuse_unknown_keys(kOutputKeys);
  if (!t.has("kind")) t.fail_missing("kind", "\"png\", \"mp4\", \"frames\" or \"gltf\"");
  OutputDef out;
  const std::size_t kind = *optional_choice(t, "kind", kKindNames);
  out.kind = kKinds[kind];
  out.path = read_path(t, out.kind, kKindNames[kind]);

  out.at = duration;
  if (t.has("at") && out.kind != OutputDef::Kind::Png)
    t.fail("at", "found 'at' with kind = \"" + std::string(kKindNames[kind]) +
                     "\", expected 'at' only for kind = \"png\" (a video shows "
                     "[animation].duration)");
  if (auto at = t.optional_number("at", Quantity::Time)) {
    if (!(*at >= 0 && *at <= duration))
      t.fail("at", "found " + format_number(*at) +
                       " s, expected 0 <= at <= [simulation].duration (" + format_number(duration) +
                       " s)");
    out.at = *at;
  }
  if (t.has("shutter") && out.kind != OutputDef::Kind::Png)
    t.fail("shutter", "found 'shutter' with kind = \"" + std::string(kKindNames[kind]) +
                          "\", expected 'shutter' only for kind = \"png\" (an animation's is "
                          "[animation].shutter)");
  if (auto shutter = optional_bounded(t, "shutter", Quantity::Angle, options::kShutter))
    out.shutter_deg = *shutter;
  if (t.has("size") && out.kind == OutputDef::Kind::Gltf)
    t.fail("size",
           "found 'size' with kind = \"gltf\", expected 'size' only for kind = \"png\", "
           "\"mp4\" or \"frames\" (a glTF file has no image size)");
  if (auto size = optional_image_size(t, "size")) {
    out.width = size->width;
    out.height = size->height;
  }
  return out;
}

}  // namespace

void read_outputs(const TableReader& root, Scene& scene) {
  std::vector<OutputDef>& outputs = scene.rendering.outputs;
  outputs.clear();
  const toml::node* n = root.node("output");
  if (!n) return;
  const toml::array* list = n->as_array();
  if (!list) root.fail_found("output", "[[output]] tables (an array of tables)");

  std::set<std::filesystem::path> paths;
  bool mp4 = false, frames = false, gltf = false;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::node& entry = (*list)[i];
    const std::string path = "output[" + std::to_string(i) + "]";
    if (!entry.is_table())
      root.fail_node(
          entry, path,
          "found " + describe_node(entry) + ", expected a table [[output]] with kind and path");
    const TableReader t(*entry.as_table(), path, root.file());
    OutputDef out = read_output(t, scene.simulation.duration);
    if (!paths.insert(out.path).second)
      t.fail("path", "found \"" + out.path.string() +
                         "\" again, expected each output to have its own path");
    // One animation per scene: it may go to one mp4 and one frames folder at the same time.
    if (out.kind == OutputDef::Kind::Mp4 || out.kind == OutputDef::Kind::Frames) {
      bool& seen = out.kind == OutputDef::Kind::Mp4 ? mp4 : frames;
      if (seen)
        t.fail("kind", "found a second output of kind = \"" +
                           std::string(out.kind == OutputDef::Kind::Mp4 ? "mp4" : "frames") +
                           "\", expected at most one mp4 and one frames output per scene (they "
                           "show the same animation)");
      seen = true;
    }
    if (out.kind == OutputDef::Kind::Gltf && std::exchange(gltf, true))
      t.fail("kind",
             "found a second output of kind = \"gltf\", expected at most one gltf output "
             "per scene (it holds the whole motion)");
    outputs.push_back(std::move(out));
  }
}

}  // namespace toptrace::scene
