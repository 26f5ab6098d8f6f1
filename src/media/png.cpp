#include "media/png.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "util/atomic_file.hpp"
#include "util/error.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace toptrace::media {
namespace {

// stb's encoder hands the PNG to this callback in pieces.
void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* bytes = static_cast<const unsigned char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// Writes all of `bytes` to `path`, or throws naming the system's reason. stbi_write_png itself
// ignores the results of fwrite and fclose, so a full disk would leave a truncated PNG that
// looked written.
void write_bytes(const std::filesystem::path& path, const std::filesystem::path& shown,
                 const std::vector<unsigned char>& bytes) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "wb"));
  if (!f) throw RuntimeError("cannot write PNG " + shown.string() + ": " + std::strerror(errno));
  int error = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size() ||
      std::fflush(f.get()) != 0)
    error = errno;
  if (std::fclose(f.release()) != 0 && error == 0) error = errno;
  if (error != 0)
    throw RuntimeError("cannot write PNG " + shown.string() + ": " + std::strerror(error));
}

// stb keeps the reason of its last failure in a thread-local pointer and leaves it unset (or
// stale, from an earlier file) on some paths, e.g. a file that ends before IEND. Cleared before
// each call, so a message never shows another file's reason.
void clear_failure_reason() {
  stbi__g_failure_reason = nullptr;
}
std::string failure_reason() {
  const char* reason = stbi_failure_reason();
  return reason && *reason ? reason : "corrupt or truncated data";
}

}  // namespace

void write_png(const std::filesystem::path& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0)
    throw RuntimeError("cannot write an empty image to " + path.string());
  std::vector<unsigned char> bytes;
  if (!stbi_write_png_to_func(&append_bytes, &bytes, image.width, image.height, 4,
                              image.rgba.data(), image.width * 4))
    throw RuntimeError("cannot encode PNG " + path.string());
  AtomicFile file(path);
  write_bytes(file.temp_path(), path, bytes);
  file.commit();
}

Image decode_png(std::span<const std::uint8_t> bytes, const std::string& name) {
  if (bytes.size() > static_cast<std::size_t>(INT32_MAX))
    throw InputError(name + ": cannot read PNG: the file is larger than 2 GiB");
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int size = static_cast<int>(bytes.size());
  int w = 0, h = 0, channels = 0;
  // The header first: a few bytes may claim a huge image (a decompression bomb).
  clear_failure_reason();
  if (!stbi_info_from_memory(data, size, &w, &h, &channels)) {
    // stb reports every header failure as "unknown image type"; say which kind it is.
    constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    const bool signed_png =
        bytes.size() >= 8 && std::equal(bytes.begin(), bytes.begin() + 8, kSignature);
    throw InputError(name + ": cannot read PNG: " +
                     (signed_png ? "its header (IHDR) is invalid, truncated, or claims an image "
                                   "too large to decode"
                                 : "not a PNG file (no PNG signature)"));
  }
  if (static_cast<double>(w) * h > kMaxPngPixels)
    throw InputError(name + ": cannot read PNG: it is " + std::to_string(w) + "x" +
                     std::to_string(h) + " pixels, expected at most " +
                     std::to_string(kMaxPngPixels) + " pixels");
  clear_failure_reason();
  std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> pixels(
      stbi_load_from_memory(data, size, &w, &h, &channels, 4), &stbi_image_free);
  if (!pixels) throw InputError(name + ": cannot read PNG: " + failure_reason());
  Image image(w, h);
  std::copy(pixels.get(), pixels.get() + image.rgba.size(), image.rgba.begin());
  return image;
}

Image read_png(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read PNG: cannot open the file");
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                        std::istreambuf_iterator<char>()};
  if (in.bad()) throw InputError(path.string() + ": cannot read PNG: read error");
  return decode_png(bytes, path.string());
}

}  // namespace toptrace::media
