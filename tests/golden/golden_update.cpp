// golden_update [--source DIR] [--dry-run] [--renders DIR]: renders every golden entry, prints
// what changed against tests/golden/golden.json (added, removed, changed with their distances)
// and, unless --dry-run, rewrites golden.json and the thumbnails. --renders DIR also writes each
// render at the golden size as DIR/<id>.png, to look at. The only program that writes
// tests/golden/; run it through scripts/update-golden.sh.
#include <fmt/format.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <set>

#include "golden_check.hpp"
#include "golden_entries.hpp"
#include "golden_library.hpp"
#include "golden_render.hpp"
#include "media/image_hash.hpp"
#include "media/png.hpp"

using namespace toptrace;
using namespace toptrace::golden;

namespace {

struct Rendered {
  Library library;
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
      renderer.emplace(frames->scene());
      out.library.environment = renderer->environment();
    }
    Image image = renderer->render(frames->frame_of(spec));
    const media::ImageHashes h = media::hash_image(image);
    out.library.images[spec.id] = {
        spec.scene,   spec.kind, spec.t,  spec.frame, image.width,
        image.height, h.sha256,  h.phash, h.dhash,    thumbnail_name(spec.id)};
    if (!renders_dir.empty()) {
      std::filesystem::create_directories(renders_dir);
      media::write_png(renders_dir / (spec.id + ".png"), image);
    }
    out.thumbnails[spec.id] = media::thumbnail(image, golden_tolerance().thumbnail_side);
    out.images[spec.id] = std::move(image);
  }
  return out;
}

std::string change_of(const Entry& before, const std::filesystem::path& golden_dir,
                      const Image& result, bool same_environment) {
  const std::filesystem::path thumb_file = golden_dir / before.thumbnail;
  if (!std::filesystem::exists(thumb_file)) return "its thumbnail is missing";
  const EntryCheck c = check_entry(before, media::read_png(thumb_file), result, same_environment);
  return fmt::format("{} [{}]", c.message,
                     c.perceptual.pass ? "looks the same: exact pixels only" : "VISIBLE change");
}

// Prints every difference; returns how many entries were added, removed or changed.
int report_changes(const std::optional<Library>& old, const Rendered& now,
                   const std::filesystem::path& golden_dir) {
  int added = 0, removed = 0, changed = 0, same = 0;
  const bool same_environment = old && old->environment == now.library.environment;
  if (old && !same_environment)
    std::printf("environment: %s -> %s\n", describe(old->environment).c_str(),
                describe(now.library.environment).c_str());
  for (const auto& [id, e] : now.library.images) {
    const auto it = old ? old->images.find(id) : std::map<std::string, Entry>::const_iterator{};
    if (!old || it == old->images.end()) {
      std::printf("added    %s (%s, t = %g s)\n", id.c_str(), e.scene.c_str(), e.t);
      ++added;
    } else if (it->second == e && std::filesystem::exists(golden_dir / e.thumbnail)) {
      ++same;
    } else {
      std::printf("changed  %s: %s\n", id.c_str(),
                  change_of(it->second, golden_dir, now.images.at(id), same_environment).c_str());
      ++changed;
    }
  }
  if (old)
    for (const auto& [id, e] : old->images)
      if (!now.library.images.count(id)) {
        std::printf("removed  %s (%s)\n", id.c_str(), e.scene.c_str());
        ++removed;
      }
  std::printf("%zu entries: %d added, %d removed, %d changed, %d unchanged%s\n",
              now.library.images.size(), added, removed, changed, same,
              old && !same_environment ? " (new environment)" : "");
  return added + removed + changed + (old && same_environment ? 0 : 1);
}

// Thumbnails of new and changed entries, stale ones removed, then golden.json.
void write_files(const std::filesystem::path& golden_dir, const std::optional<Library>& old,
                 const Rendered& now) {
  std::filesystem::create_directories(golden_dir / "thumbs");
  std::set<std::filesystem::path> named;
  for (const auto& [id, e] : now.library.images) {
    named.insert(std::filesystem::path(e.thumbnail).filename());
    const auto it = old ? old->images.find(id) : std::map<std::string, Entry>::const_iterator{};
    const bool same = old && it != old->images.end() && it->second == e &&
                      std::filesystem::exists(golden_dir / e.thumbnail);
    if (!same) media::write_png(golden_dir / e.thumbnail, now.thumbnails.at(id));
  }
  // Thumbnails of removed entries, or left by hand or by an interrupted run.
  for (const auto& f : std::filesystem::directory_iterator(golden_dir / "thumbs"))
    if (!named.count(f.path().filename())) std::filesystem::remove(f.path());
  write_library(golden_dir / "golden.json", now.library);
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path source = TOPTRACE_SOURCE_DIR;
  bool dry_run = false;
  std::filesystem::path renders_dir;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--dry-run") == 0) {
      dry_run = true;
    } else if (std::strcmp(argv[i], "--source") == 0 && i + 1 < argc) {
      source = argv[++i];
    } else if (std::strcmp(argv[i], "--renders") == 0 && i + 1 < argc) {
      renders_dir = argv[++i];
    } else {
      std::fprintf(stderr, "usage: golden_update [--source DIR] [--dry-run] [--renders DIR]\n");
      return 2;
    }
  }
  try {
    const std::filesystem::path golden_dir = source / "tests/golden";
    std::optional<Library> old;
    if (std::filesystem::exists(golden_dir / "golden.json"))
      old = read_library(golden_dir / "golden.json");

    const std::vector<EntrySpec> specs = all_entries(source);
    for (const EntrySpec& s : specs)
      if (!s.error.empty()) {
        std::fprintf(stderr, "golden_update: %s does not load: %s\n", s.scene.c_str(),
                     s.error.c_str());
        return 2;
      }
    const Rendered now = render_all(source, specs, renders_dir);
    const int changes = report_changes(old, now, golden_dir);
    if (dry_run) {
      std::printf("dry run: nothing written\n");
      return 0;
    }
    if (changes == 0) {
      std::printf("nothing to write\n");
      return 0;
    }
    write_files(golden_dir, old, now);
    std::printf("wrote %s and its thumbnails; review with git diff, then commit tests/golden/\n",
                (golden_dir / "golden.json").string().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "golden_update: %s\n", e.what());
    return 1;
  }
}
