#include "scene/sweep_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <memory>

#include "scene/scene.hpp"
#include "scene/scene_variant_impl.hpp"
#include "scene/toml_reader.hpp"
#include "scene/value_readers.hpp"
#include "scene/work_estimate.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 3> kSweepKeys = {"scene", "combine", "vary"};
constexpr std::array<std::string_view, 2> kCombineNames = {"product", "zip"};

std::string text_of(const std::filesystem::path& file) {
  return read_input_file(file, kMaxTextInputBytes, "sweep file");
}

struct VaryKey {
  std::string key;
  const toml::array* values;
};

// The [vary] keys in the order written (toml++ keeps tables sorted by key).
std::vector<VaryKey> vary_keys(const TableReader& vary) {
  std::vector<VaryKey> keys;
  for (auto&& [key, value] : vary.table()) {
    const std::string name(key.str());
    const toml::array* list = value.as_array();
    if (!list || list->empty())
      vary.fail(name, "found " + describe_node(value) + ", expected a non-empty list of values " +
                          "for the scene key \"" + name + "\", one per job");
    keys.push_back({name, list});
  }
  std::sort(keys.begin(), keys.end(), [&](const VaryKey& a, const VaryKey& b) {
    const auto pa = vary.table().get(a.key)->source().begin,
               pb = vary.table().get(b.key)->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  return keys;
}

}  // namespace

Sweep load_sweep(const std::filesystem::path& file) {
  return parse_sweep(text_of(file), file);
}

Sweep parse_sweep(std::string_view text, const std::filesystem::path& file, std::size_t max_jobs) {
  const toml::table document = parse_toml(text, file.string());
  const TableReader root(document, "", file.string());
  root.refuse_unknown_keys(kSweepKeys);
  Sweep sweep;
  sweep.file = file;
  const std::string scene = root.required_string("scene");
  sweep.scene = (file.parent_path() / scene).lexically_normal();
  std::error_code looked_up;  // a name too long or a loop is the user's input, not a crash
  if (!std::filesystem::is_regular_file(sweep.scene, looked_up))
    root.fail("scene", "found \"" + scene + "\", which names no file (" + sweep.scene.string() +
                           (looked_up ? ": " + looked_up.message() : std::string()) +
                           "), expected a scene file relative to the sweep file");
  if (auto i = optional_choice(root, "combine", kCombineNames))
    sweep.combine = *i == 0 ? Sweep::Combine::Product : Sweep::Combine::Zip;
  if (!root.has("vary")) root.fail_missing("vary", "a table of dotted scene keys, each a list");
  const TableReader vary = *root.optional_table("vary");
  const std::vector<VaryKey> keys = vary_keys(vary);
  if (keys.empty()) vary.fail_table("found an empty sweep, expected at least one key to vary");
  for (const VaryKey& k : keys) sweep.keys.push_back(k.key);

  // The combinations: zip takes the i-th value of every list, product every tuple (first key
  // slowest).
  std::vector<std::vector<std::size_t>> picks;
  if (sweep.combine == Sweep::Combine::Zip) {
    for (const VaryKey& k : keys)
      if (k.values->size() != keys.front().values->size())
        vary.fail(k.key, fmt::format("found {} value{}, expected {} like \"{}\" (combine = \"zip\" "
                                     "takes the i-th value of every list)",
                                     k.values->size(), k.values->size() == 1 ? "" : "s",
                                     keys.front().values->size(), keys.front().key));
    if (keys.front().values->size() > max_jobs)  // the job cap holds for zip as well
      vary.fail(keys.front().key, fmt::format("found {} values, expected at most {} jobs",
                                              keys.front().values->size(), max_jobs));
    for (std::size_t i = 0; i < keys.front().values->size(); ++i)
      picks.emplace_back(keys.size(), i);
  } else {
    double total = 1;
    for (const VaryKey& k : keys) total *= static_cast<double>(k.values->size());
    if (total > static_cast<double>(max_jobs))
      vary.fail_table(fmt::format("found {:g} jobs, expected at most {}", total, max_jobs));
    picks.push_back({});
    for (const VaryKey& k : keys) {
      std::vector<std::vector<std::size_t>> next;
      for (const auto& p : picks)
        for (std::size_t i = 0; i < k.values->size(); ++i) {
          next.push_back(p);
          next.back().push_back(i);
        }
      picks = std::move(next);
    }
  }
  const int width = std::max<int>(4, static_cast<int>(std::to_string(picks.size() - 1).size()));
  for (std::size_t j = 0; j < picks.size(); ++j) {
    SceneVariant::Impl impl;
    SweepJob job;
    job.index = j;
    job.folder = fmt::format("job-{:0{}}", j, width);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const toml::node& value = (*keys[i].values)[picks[j][i]];
      impl.settings.push_back(
          make_setting(keys[i].key, value, file.string(), vary.where(keys[i].key)));
      job.values.push_back(toml_value_text(value));
      job.values_json.push_back(toml_value_json(value));
    }
    job.variant = SceneVariant(std::make_shared<const SceneVariant::Impl>(std::move(impl)));
    // Every job's scene is read now, so a bad value is refused before anything runs; and its
    // work estimated (work_estimate.hpp), named by the sweep file whose values make it too much.
    const std::string job_text =
        fmt::format("job {} of {}: {}", j, picks.size(), job.variant.describe());
    Scene job_scene;
    try {
      job_scene = load_scene(sweep.scene, job.variant);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + " (" + job_text + ")");
    }
    try {
      check_scene_work(job_scene);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}: {}", file.string(), job_text, e.what()));
    }
    sweep.jobs.push_back(std::move(job));
  }
  return sweep;
}

}  // namespace toptrace::scene
