// golden_update [--source DIR] [--dry-run] [--renders DIR]: renders every golden entry, prints what
// changed against tests/golden/golden.json (added, removed, changed with their distances) and,
// unless
// --dry-run, rewrites golden.json and the thumbnails. --renders DIR also writes every render at
// full golden size as DIR/<id>.png, to look at. The only thing that writes tests/golden/;
// run it through scripts/update-golden.sh.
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

std::string change_of(const Entry& old_entry, const std::filesystem::path& golden_dir,
                      const Image& result, bool same_environment) {
  const std::filesystem::path thumb_file = golden_dir / old_entry.thumbnail;
  if (!std::filesystem::exists(thumb_file)) return "its old thumbnail is missing";
  const EntryCheck c =
      check_entry(old_entry, media::read_png(thumb_file), result, same_environment);
  return fmt::format("{} [{}]", c.message,
                     c.perceptual.pass ? "looks the same: exact pixels only" : "VISIBLE change");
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
    const std::filesystem::path library_file = golden_dir / "golden.json";
    std::optional<Library> old;
    if (std::filesystem::exists(library_file)) old = read_library(library_file);

    const std::vector<EntrySpec> specs = all_entries(source);
    for (const EntrySpec& s : specs)
      if (!s.error.empty()) {
        std::fprintf(stderr, "golden_update: %s does not load: %s\n", s.scene.c_str(),
                     s.error.c_str());
        return 2;
      }

    Library library;
    std::map<std::string, Image> results;
    std::map<std::string, Image> thumbnails;
    std::optional<SceneFrames> frames;
    std::optional<GoldenRenderer> renderer;
    for (const EntrySpec& spec : specs) {
      if (!frames || frames->scene().source != source / spec.scene) {
        renderer.reset();
        frames.emplace(scene::load_scene(source / spec.scene));
        renderer.emplace(frames->scene());
        library.environment = renderer->environment();
      }
      Image image = renderer->render(frames->frame_of(spec));
      const media::ImageHashes h = media::hash_image(image);
      Entry e{spec.scene,   spec.kind, spec.t,  spec.frame, image.width,
              image.height, h.sha256,  h.phash, h.dhash,    thumbnail_name(spec.id)};
      if (!renders_dir.empty()) {
        std::filesystem::create_directories(renders_dir);
        media::write_png(renders_dir / (spec.id + ".png"), image);
      }
      thumbnails[spec.id] = media::thumbnail(image, golden_tolerance().thumbnail_side);
      results[spec.id] = std::move(image);
      library.images[spec.id] = std::move(e);
    }

    // What changed.
    int added = 0, removed = 0, changed = 0, same = 0;
    const bool same_environment = old && old->environment == library.environment;
    if (old && !same_environment)
      std::printf("environment: %s -> %s\n", describe(old->environment).c_str(),
                  describe(library.environment).c_str());
    for (const auto& [id, e] : library.images) {
      const Entry* before = nullptr;
      if (old)
        if (const auto it = old->images.find(id); it != old->images.end()) before = &it->second;
      if (!before) {
        std::printf("added    %s (%s, t = %g s)\n", id.c_str(), e.scene.c_str(), e.t);
        ++added;
      } else if (*before == e) {
        ++same;
      } else {
        std::printf("changed  %s: %s\n", id.c_str(),
                    change_of(*before, golden_dir, results[id], same_environment).c_str());
        ++changed;
      }
    }
    if (old)
      for (const auto& [id, e] : old->images)
        if (!library.images.count(id)) {
          std::printf("removed  %s (%s)\n", id.c_str(), e.scene.c_str());
          ++removed;
        }
    std::printf("%zu entries: %d added, %d removed, %d changed, %d unchanged\n",
                library.images.size(), added, removed, changed, same);
    if (dry_run) {
      std::printf("dry run: nothing written\n");
      return 0;
    }
    if (old && added + removed + changed == 0 && same_environment) {
      std::printf("nothing to write\n");
      return 0;
    }

    std::filesystem::create_directories(golden_dir / "thumbs");
    for (const auto& [id, e] : library.images) {
      const bool keep = old && old->images.count(id) && old->images.at(id) == e &&
                        std::filesystem::exists(golden_dir / e.thumbnail);
      if (!keep) media::write_png(golden_dir / e.thumbnail, thumbnails[id]);
    }
    if (old)
      for (const auto& [id, e] : old->images)
        if (!library.images.count(id)) std::filesystem::remove(golden_dir / e.thumbnail);
    // Thumbnails that belong to no entry (left by hand or by an interrupted run).
    std::set<std::string> named;
    for (const auto& [id, e] : library.images)
      named.insert(std::filesystem::path(e.thumbnail).filename());
    for (const auto& f : std::filesystem::directory_iterator(golden_dir / "thumbs"))
      if (!named.count(f.path().filename())) std::filesystem::remove(f.path());
    write_library(library_file, library);
    std::printf("wrote %s and %zu thumbnails; review with git diff, then commit tests/golden/\n",
                library_file.string().c_str(), library.images.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "golden_update: %s\n", e.what());
    return 1;
  }
}
