#include "golden_library.hpp"

#include "media/image_hash.hpp"

namespace toptrace::golden {

std::filesystem::path golden_dir(const std::filesystem::path& source_dir) {
  return source_dir / "tests/golden";
}

std::filesystem::path library_file(const std::filesystem::path& source_dir) {
  return golden_dir(source_dir) / "golden.json";
}

media::GoldenTolerance golden_tolerance() {
  return media::GoldenTolerance{};
}

media::LibraryEntry golden_entry(const EntrySpec& spec, const Image& image) {
  const media::ImageHashes h = media::hash_image(image);
  const media::Baseline baseline{
      image.width, image.height, h.sha256, h.phash, h.dhash, thumbnail_name(spec.id), 0};
  return {spec.scene, spec.kind, spec.frame, spec.t, {baseline}};
}

}  // namespace toptrace::golden
