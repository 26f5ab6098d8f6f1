#include "golden_entries.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "scene/scene.hpp"
#include "scene/scene_motion.hpp"

namespace toptrace::golden {
namespace {

constexpr const char* kSceneDirs[] = {"scenes", "scenes/paper", "tests/golden/scenes"};
constexpr const char* kTestScenePrefix = "golden-";
constexpr const char* kPaperPrefix = "paper.";

std::string id_stem(const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.parent_path() == "tests/golden/scenes") return kTestScenePrefix + p.stem().string();
  if (p.parent_path() == "scenes/paper") return kPaperPrefix + p.stem().string();
  return p.stem().string();
}

bool is_picture_figure(const scene::Scene& s) {
  using Kind = scene::FigureDef::Kind;
  return s.figure && s.figure->kind != Kind::Video && s.figure->kind != Kind::Equivalence;
}

}  // namespace

std::vector<std::filesystem::path> golden_scene_files(const std::filesystem::path& source_dir) {
  std::vector<std::filesystem::path> files;
  for (const char* dir : kSceneDirs) {
    const std::filesystem::path folder = source_dir / dir;
    if (!std::filesystem::is_directory(folder)) continue;
    for (const auto& e : std::filesystem::directory_iterator(folder))
      if (e.is_regular_file() && e.path().extension() == ".toml" &&
          e.path().filename() != "figures.toml")  // a figure set's file, not a scene
        files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::int64_t animation_frame_count(const scene::Scene& s) {
  const options::AnimationOptions& a = s.rendering.animation;
  return options::frame_count(scene::animation_span(s), a.fps, a.speed);
}

double animation_frame_time(const scene::Scene& s, std::int64_t k) {
  const options::AnimationOptions& a = s.rendering.animation;
  return options::frame_time(k, scene::animation_span(s), a.fps, a.speed);
}

std::vector<EntrySpec> entries_of(const scene::Scene& s, const std::string& relative) {
  const std::string stem = id_stem(relative);
  const auto& outputs = s.rendering.outputs;
  using Kind = scene::OutputDef::Kind;

  std::vector<EntrySpec> entries;
  // A figure of the paper's set is one picture; a video of it, its first, middle and last frames;
  // the equivalence check draws nothing.
  if (s.figure) {
    if (is_picture_figure(s)) return {{stem + ".figure", relative, "figure", 0, -1, {}}};
    if (s.figure->kind != scene::FigureDef::Kind::Video) return {};
  }
  const auto png = std::find_if(outputs.begin(), outputs.end(),
                                [](const scene::OutputDef& o) { return o.kind == Kind::Png; });
  if (!s.figure)
    entries.push_back({stem + ".still",
                       relative,
                       "still",
                       png != outputs.end() ? png->at : s.simulation.duration,
                       -1,
                       {}});

  const bool animated =
      s.figure || std::any_of(outputs.begin(), outputs.end(), [](const scene::OutputDef& o) {
        return o.kind == Kind::Mp4 || o.kind == Kind::Frames;
      });
  if (animated) {
    const std::int64_t n = animation_frame_count(s);
    std::vector<std::int64_t> frames = {0, (n - 1) / 2, n - 1};
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    for (const std::int64_t k : frames)
      entries.push_back({fmt::format("{}.frame{:05}", stem, k),
                         relative,
                         "frame",
                         animation_frame_time(s, k),
                         k,
                         {}});
  }
  return entries;
}

std::vector<EntrySpec> all_entries(const std::filesystem::path& source_dir) {
  std::vector<EntrySpec> all;
  for (const std::filesystem::path& file : golden_scene_files(source_dir)) {
    const std::string relative = file.lexically_relative(source_dir).generic_string();
    try {
      const scene::Scene s = scene::load_scene(file);
      for (EntrySpec& e : entries_of(s, relative)) all.push_back(std::move(e));
    } catch (const std::exception& error) {
      all.push_back({id_stem(relative) + ".still", relative, "still", 0, -1, error.what()});
    }
  }
  return all;
}

double simulated_until(const scene::Scene& s) {
  double t_end = scene::latest_output_time(s);
  for (const EntrySpec& e : entries_of(s, "")) t_end = std::max(t_end, e.t);
  return t_end;
}

std::string thumbnail_name(const std::string& id) {
  return "thumbs/" + id + ".png";
}

}  // namespace toptrace::golden
