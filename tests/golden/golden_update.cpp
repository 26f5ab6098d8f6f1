// golden_update [--source DIR] [--dry-run] [--renders DIR] [--convert]: renders every golden
// entry, prints what changed against tests/golden/golden.json (added, removed, changed with their
// distances) and, unless --dry-run, rewrites golden.json and the thumbnails. --renders DIR also
// writes each render at the golden size as DIR/<id>.png, to look at. --convert renders nothing:
// it rewrites golden.json in the current library version with every hash and thumbnail as they
// are. The only program that writes tests/golden/; run it through scripts/update-golden.sh.
#include <fmt/format.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <set>

#include "golden_entries.hpp"
#include "golden_library.hpp"
#include "golden_render.hpp"
#include "media/png.hpp"
#include "regression/baseline_check.hpp"

using namespace toptrace;
using namespace toptrace::golden;

namespace {

struct Rendered {
  regression::HashLibrary library;
  std::map<std::string, Image> images;
  std::map<std::string, Image> thumbnails;
};

// Every entry, one scene at a time (one simulation and one renderer per scene).
Rendered render_all(const std::filesystem::path& source, const std::vector<EntrySpec>& specs,
                    const std::filesystem::path& renders_dir) {
  Rendered out;
  std::optional<SceneFrames> frames;
  std::optional<GoldenRenderer> renderer;
  for (const EntrySpec& spec : specs) {
    if (!frames || frames->scene().source != source / spec.scene) {
      renderer.reset();
      frames.emplace(scene::load_scene(source / spec.scene));
      renderer.emplace(frames->scene(), frames->right_scene());
      out.library.environments = {renderer->environment()};
    }
    Image image = render_entry(spec, *frames, *renderer, source);
    out.library.entries[spec.id] = golden_entry(spec, image, frames->text_of(spec));
    if (!renders_dir.empty()) {
      std::filesystem::create_directories(renders_dir);
      media::write_png(renders_dir / (spec.id + ".png"), image);
    }
    out.thumbnails[spec.id] = media::thumbnail(image, golden_tolerance().thumbnail_side);
    out.images[spec.id] = std::move(image);
  }
  return out;
}

bool thumbnails_exist(const regression::LibraryEntry& e, const std::filesystem::path& golden_dir) {
  for (const regression::Baseline& b : e.baselines)
    if (!std::filesystem::exists(golden_dir / b.thumbnail)) return false;
  return true;
}

std::string change_of(const regression::LibraryEntry& before, const regression::HashLibrary& old,
                      const std::filesystem::path& golden_dir, const Image& result,
                      const regression::Environment& now,
                      const std::optional<std::string>& now_text) {
  if (!thumbnails_exist(before, golden_dir)) return "its thumbnail is missing";
  std::vector<Image> thumbs;
  for (const regression::Baseline& b : before.baselines)
    thumbs.push_back(media::read_png(golden_dir / b.thumbnail));
  const regression::EntryCheck c = regression::check_entry(
      before, thumbs, regression::digest(result, golden_tolerance().thumbnail_side),
      kGoldenCheckMode, now, old.environments, golden_tolerance());
  const std::string text = text_problem(before.text, now_text);
  return fmt::format(
      "{} [{}]{}", c.message,
      c.best.perceptual.pass ? "looks the same: exact pixels only" : "VISIBLE change",
      text.empty() ? "" : "; " + text);
}

std::string describe_all(const std::vector<regression::Environment>& environments) {
  std::string text;
  for (const auto& e : environments) text += (text.empty() ? "" : "; ") + regression::describe(e);
  return text;
}

// Prints every difference; returns how many entries were added, removed or changed.
int report_changes(const std::optional<regression::HashLibrary>& old, const Rendered& now,
                   const std::filesystem::path& golden_dir) {
  int added = 0, removed = 0, changed = 0, same = 0;
  const bool same_environment = old && old->environments == now.library.environments;
  if (old && !same_environment)
    std::printf("environment: %s -> %s\n", describe_all(old->environments).c_str(),
                describe_all(now.library.environments).c_str());
  const regression::Environment now_env = now.library.environments.empty()
                                              ? regression::Environment{}
                                              : now.library.environments.front();
  for (const auto& [id, e] : now.library.entries) {
    const auto it = old ? old->entries.find(id)
                        : std::map<std::string, regression::LibraryEntry>::const_iterator{};
    if (!old || it == old->entries.end()) {
      std::printf("added    %s (%s, t = %g s)\n", id.c_str(), e.file.c_str(), e.t.value_or(0));
      ++added;
    } else if (it->second == e && thumbnails_exist(e, golden_dir)) {
      ++same;
    } else {
      std::printf(
          "changed  %s: %s\n", id.c_str(),
          change_of(it->second, *old, golden_dir, now.images.at(id), now_env, e.text).c_str());
      ++changed;
    }
  }
  if (old)
    for (const auto& [id, e] : old->entries)
      if (!now.library.entries.count(id)) {
        std::printf("removed  %s (%s)\n", id.c_str(), e.file.c_str());
        ++removed;
      }
  const bool old_format = old && old->version != regression::kHashLibraryVersion;
  std::printf("%zu entries: %d added, %d removed, %d changed, %d unchanged%s%s\n",
              now.library.entries.size(), added, removed, changed, same,
              old && !same_environment ? " (new environment)" : "",
              old_format ? " (library format upgraded)" : "");
  return added + removed + changed + (old && same_environment && !old_format ? 0 : 1);
}

// Thumbnails of new and changed entries, stale ones removed, then golden.json.
void write_files(const std::filesystem::path& golden_dir,
                 const std::optional<regression::HashLibrary>& old, const Rendered& now) {
  std::filesystem::create_directories(golden_dir / "thumbs");
  std::set<std::filesystem::path> named;
  for (const auto& [id, e] : now.library.entries) {
    const std::string& thumb = e.baselines.front().thumbnail;
    named.insert(std::filesystem::path(thumb).filename());
    const auto it = old ? old->entries.find(id)
                        : std::map<std::string, regression::LibraryEntry>::const_iterator{};
    const bool same =
        old && it != old->entries.end() && it->second == e && thumbnails_exist(e, golden_dir);
    if (!same) media::write_png(golden_dir / thumb, now.thumbnails.at(id));
  }
  // Thumbnails of removed entries, or left by hand or by an interrupted run.
  for (const auto& f : std::filesystem::directory_iterator(golden_dir / "thumbs"))
    if (!named.count(f.path().filename())) std::filesystem::remove(f.path());
  regression::write_hash_library(golden_dir / "golden.json", now.library);
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path source = TOPTRACE_SOURCE_DIR;
  bool dry_run = false, convert = false;
  std::filesystem::path renders_dir;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--dry-run") == 0) {
      dry_run = true;
    } else if (std::strcmp(argv[i], "--convert") == 0) {
      convert = true;
    } else if (std::strcmp(argv[i], "--source") == 0 && i + 1 < argc) {
      source = argv[++i];
    } else if (std::strcmp(argv[i], "--renders") == 0 && i + 1 < argc) {
      renders_dir = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: golden_update [--source DIR] [--dry-run] [--renders DIR] [--convert]\n");
      return 2;
    }
  }
  try {
    const std::filesystem::path dir = golden_dir(source);
    std::optional<regression::HashLibrary> old;
    if (std::filesystem::exists(library_file(source)))
      old = regression::read_hash_library(library_file(source));

    if (convert) {
      if (!old) throw std::runtime_error(library_file(source).string() + " does not exist");
      std::printf("%s: version %d -> %d, %zu entries; no hash or thumbnail changed\n",
                  library_file(source).string().c_str(), old->version,
                  regression::kHashLibraryVersion, old->entries.size());
      if (!dry_run) regression::write_hash_library(library_file(source), *old);
      return 0;
    }

    const std::vector<EntrySpec> specs = all_entries(source);
    for (const EntrySpec& s : specs)
      if (!s.error.empty()) {
        std::fprintf(stderr, "golden_update: %s does not load: %s\n", s.scene.c_str(),
                     s.error.c_str());
        return 2;
      }
    const Rendered now = render_all(source, specs, renders_dir);
    const int changes = report_changes(old, now, dir);
    if (dry_run) {
      std::printf("dry run: nothing written\n");
      return 0;
    }
    if (changes == 0) {
      std::printf("nothing to write\n");
      return 0;
    }
    write_files(dir, old, now);
    std::printf("wrote %s and its thumbnails; review with git diff, then commit tests/golden/\n",
                library_file(source).string().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "golden_update: %s\n", e.what());
    return 1;
  }
}
