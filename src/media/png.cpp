#include "media/png.hpp"

#include <algorithm>
#include <cctype>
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

constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::uint32_t big_endian32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

// "" when every chunk's length fits in the bytes that follow it, else what is wrong. stb_image
// grows its IDAT buffer to a chunk's claimed length before it reads the chunk, so 1 kB of PNG
// claiming a 2 GB IDAT made it allocate 2 GB (found by fuzz/png_fuzz.cpp).
std::string chunk_length_problem(std::span<const std::uint8_t> bytes) {
  std::size_t at = sizeof kSignature;
  for (int index = 0; at + 8 <= bytes.size(); ++index) {
    const std::uint32_t length = big_endian32(bytes.data() + at);
    std::string type(reinterpret_cast<const char*>(bytes.data() + at + 4), 4);
    for (char& c : type)
      if (!std::isalpha(static_cast<unsigned char>(c))) c = '?';  // a corrupt type, shown safely
    if (length > 0x7fffffffu || length + std::size_t{12} > bytes.size() - at)
      return "chunk " + std::to_string(index) + " (" + type + ", at byte " + std::to_string(at) +
             ") claims " + std::to_string(length) + " bytes, but only " +
             std::to_string(bytes.size() - at) + " remain (truncated or corrupt)";
    if (type == "IEND") return "";
    at += length + std::size_t{12};
  }
  return "";  // a missing IEND is stb's to report
}

// The PNG without its empty IDAT chunks (legal, and they carry nothing): stb_image copies a
// chunk into its IDAT buffer with memcpy, which for an empty first IDAT is memcpy(NULL, p, 0),
// undefined behaviour (found by fuzz/png_fuzz.cpp). Empty when there are none to drop.
std::vector<std::uint8_t> without_empty_idat(std::span<const std::uint8_t> bytes) {
  std::vector<std::uint8_t> out;
  std::size_t at = sizeof kSignature, copied = 0;
  while (at + 8 <= bytes.size()) {
    const std::size_t length = big_endian32(bytes.data() + at);
    if (length == 0 && std::equal(bytes.begin() + at + 4, bytes.begin() + at + 8, "IDAT")) {
      out.insert(out.end(), bytes.begin() + copied, bytes.begin() + at);
      copied = at + 12;
    }
    at += length + 12;  // lengths were checked by chunk_length_problem
  }
  if (copied == 0) return {};
  out.insert(out.end(), bytes.begin() + std::min(copied, bytes.size()), bytes.end());
  return out;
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

Image decode_png(std::span<const std::uint8_t> bytes, const std::string& name,
                 std::int64_t max_pixels) {
  if (bytes.size() > static_cast<std::size_t>(INT32_MAX))
    throw InputError(name + ": cannot read PNG: the file is larger than 2 GiB");
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  int size = static_cast<int>(bytes.size());
  int w = 0, h = 0, channels = 0;
  // The header first: a few bytes may claim a huge image (a decompression bomb).
  clear_failure_reason();
  if (!stbi_info_from_memory(data, size, &w, &h, &channels)) {
    // stb reports every header failure as "unknown image type"; say which kind it is.
    const bool signed_png =
        bytes.size() >= 8 && std::equal(bytes.begin(), bytes.begin() + 8, kSignature);
    throw InputError(name + ": cannot read PNG: " +
                     (signed_png ? "its header (IHDR) is invalid, truncated, or claims an image "
                                   "too large to decode"
                                 : "not a PNG file (no PNG signature)"));
  }
  if (static_cast<double>(w) * h > static_cast<double>(max_pixels))
    throw InputError(name + ": cannot read PNG: it is " + std::to_string(w) + "x" +
                     std::to_string(h) + " pixels, expected at most " + std::to_string(max_pixels) +
                     " pixels");
  if (const std::string problem = chunk_length_problem(bytes); !problem.empty())
    throw InputError(name + ": cannot read PNG: " + problem);
  const std::vector<std::uint8_t> cleaned = without_empty_idat(bytes);
  if (!cleaned.empty()) {
    data = cleaned.data();
    size = static_cast<int>(cleaned.size());
  }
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
