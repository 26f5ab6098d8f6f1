// [[output]]: the files a render writes, in order, each relative to the output folder. What each
// kind takes and names is its row of scene/output_kinds.hpp.
#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "scene/output_kinds.hpp"
#include "scene/output_path.hpp"
#include "scene/sections.hpp"
#include "scene/value_readers.hpp"

namespace toptrace::scene {
namespace {

// "kind", "path" and every key some kind takes.
std::vector<std::string_view> output_table_keys() {
  std::vector<std::string_view> keys = {"kind", "path"};
  for (const OutputKey& k : output_keys()) keys.push_back(k.name);
  return keys;
}

std::vector<std::string_view> output_kind_name_list() {
  std::vector<std::string_view> names;
  for (const OutputKindSpec& k : output_kind_specs()) names.push_back(k.name);
  return names;
}

bool takes_key(const OutputKindSpec& spec, std::string_view key) {
  return std::find(spec.keys.begin(), spec.keys.end(), key) != spec.keys.end();
}

// The path as written, refused unless it stays inside the output folder and names what the
// kind writes (output_path_problem: a .png file, a .mp4 file, a folder for the frames, a .glb
// file).
std::filesystem::path read_path(const TableReader& t, const OutputKindSpec& spec) {
  const std::string text = t.required_string("path");
  resolve_output_path(".", text, t.where("path"));  // refuses "", absolute paths and ".."
  const std::filesystem::path path = std::filesystem::path(text).lexically_normal();
  if (const std::optional<std::string> problem = output_path_problem(spec.kind, path))
    t.fail("path",
           "found \"" + text + "\" for kind = \"" + std::string(spec.name) + "\", " + *problem);
  return path;
}

// A key of another kind: "found 'at' with kind = \"mp4\", expected 'at' only for kind = \"png\"
// (a video shows [animation].duration)".
void refuse_keys_of_other_output_kinds(const TableReader& t, const OutputKindSpec& spec) {
  for (const OutputKey& key : output_keys()) {
    if (!t.has(key.name) || takes_key(spec, key.name)) continue;
    const std::string takers = output_kind_names(key.name);
    t.fail(key.name, "found '" + std::string(key.name) + "' with kind = \"" +
                         std::string(spec.name) + "\", expected '" + std::string(key.name) +
                         "' only for kind = " + takers + " (" + std::string(key.elsewhere) + ")");
  }
}

OutputDef read_output(const TableReader& t, double duration) {
  t.refuse_unknown_keys(output_table_keys());
  if (!t.has("kind")) t.fail_missing("kind", output_kind_names());
  OutputDef out;
  const std::vector<std::string_view> names = output_kind_name_list();
  const OutputKindSpec& spec = output_kind_specs()[*optional_choice(t, "kind", names)];
  out.kind = spec.kind;
  out.path = read_path(t, spec);
  refuse_keys_of_other_output_kinds(t, spec);

  out.at = duration;
  if (auto at = t.optional_number("at", Quantity::Time)) {
    if (!(*at >= 0 && *at <= duration))
      t.fail("at", "found " + format_number(*at) +
                       " s, expected 0 <= at <= [simulation].duration (" + format_number(duration) +
                       " s)");
    out.at = *at;
  }
  if (auto shutter = optional_bounded(t, "shutter", Quantity::Angle, options::kShutter))
    out.shutter_deg = *shutter;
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
  std::set<OutputDef::Kind> seen;  // of the kinds a scene has at most one of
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
    const OutputKindSpec& spec = output_kind_spec(out.kind);
    if (!spec.at_most_one.empty() && !seen.insert(out.kind).second)
      t.fail("kind", "found a second output of kind = \"" + std::string(spec.name) + "\", " +
                         std::string(spec.at_most_one));
    outputs.push_back(std::move(out));
  }
}

}  // namespace toptrace::scene
