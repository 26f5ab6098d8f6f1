#include "golden_library.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "regression/image_hash.hpp"

namespace toptrace::golden {

std::filesystem::path golden_dir(const std::filesystem::path& source_dir) {
  return source_dir / "tests/golden";
}

std::filesystem::path library_file(const std::filesystem::path& source_dir) {
  return golden_dir(source_dir) / "golden.json";
}

regression::GoldenTolerance golden_tolerance() {
  return regression::GoldenTolerance{};
}

regression::LibraryEntry golden_entry(const EntrySpec& spec, const Image& image,
                                      const std::optional<std::string>& text) {
  const regression::ImageHashes h = regression::hash_image(image);
  const regression::Baseline baseline{
      image.width, image.height, h.sha256, h.phash, h.dhash, thumbnail_name(spec.id), 0};
  return {spec.scene, spec.kind, spec.frame, spec.t, {baseline}, text};
}

namespace {
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t from = 0;
  while (true) {
    const std::size_t eol = text.find('\n', from);
    lines.push_back(text.substr(from, eol == std::string::npos ? std::string::npos : eol - from));
    if (eol == std::string::npos) return lines;
    from = eol + 1;
  }
}
}  // namespace

std::string text_problem(const std::optional<std::string>& recorded,
                         const std::optional<std::string>& now) {
  if (recorded == now) return {};
  if (!recorded)
    return "the picture has text but the library records none: " + std::string(kUpdateHint);
  if (!now) return "the library records text but the picture has none";
  const std::vector<std::string> a = lines_of(*recorded), b = lines_of(*now);
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string x = i < a.size() ? a[i] : "(none)", y = i < b.size() ? b[i] : "(none)";
    if (x != y) return fmt::format("text line {}: recorded \"{}\", now \"{}\"", i + 1, x, y);
  }
  return "the text differs";  // unreachable: equal lines make equal strings
}

}  // namespace toptrace::golden
