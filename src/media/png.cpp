#include "media/png.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"

namespace toptrace::media {

// libdeflate's fastest level: on rendered frames, levels 2..6 shrink the files by 1-5 % for
// twice the time, level 9 by 5 % for four times (docs/performance.md).
constexpr int kDeflateLevel = 1;

// What an encode needs besides the image: the compressor and a few reusable memory blocks for
// stb's allocations (the filtered rows, one row, the zlib stream, the file).
struct PngEncoder::Context {
  struct Block {
    std::unique_ptr<unsigned char[]> data;
    std::size_t size = 0;
    bool used = false;
  };
  std::array<Block, 4> blocks;  // stb holds at most four at once
  std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> compressor{
      nullptr, &libdeflate_free_compressor};

  void* take(std::size_t size) {
    Block* spare = nullptr;
    for (Block& b : blocks) {
      if (b.used) continue;
      if (b.size >= size) {
        b.used = true;
        return b.data.get();
      }
      if (!spare) spare = &b;
    }
    if (!spare) return nullptr;
    spare->data = std::make_unique_for_overwrite<unsigned char[]>(size);  // untouched: no faults
    spare->size = size;
    spare->used = true;
    return spare->data.get();
  }
  Block* find(const void* p) {
    for (Block& b : blocks)
      if (b.used && b.data.get() == p) return &b;
    return nullptr;
  }
};

namespace detail {

// stb_image_write's allocation and zlib hooks take no context argument, so they find the
// encoder at work on this thread here. Set only while PngEncoder::encode runs (EncodingOn).
thread_local PngEncoder::Context* encoding = nullptr;

void* stb_malloc(std::size_t size) {
  if (encoding)
    if (void* p = encoding->take(size)) return p;
  return std::malloc(size);
}

void stb_free(void* p) {
  if (!p) return;
  if (encoding)
    if (auto* block = encoding->find(p)) {
      block->used = false;
      return;
    }
  std::free(p);
}

void* stb_realloc(void* p, std::size_t old_size, std::size_t size) {
  if (!p || !encoding || !encoding->find(p)) return std::realloc(p, size);
  void* grown = stb_malloc(size);
  if (grown) std::memcpy(grown, p, std::min(old_size, size));
  stb_free(p);
  return grown;
}

// STBIW_ZLIB_COMPRESS: the filtered rows as one zlib stream, in memory stb frees with stb_free;
// nullptr tells stb it failed.
unsigned char* zlib_compress(unsigned char* data, int length, int* out_length, int /*stb level*/) {
  if (!encoding || !encoding->compressor) return nullptr;
  libdeflate_compressor* compressor = encoding->compressor.get();
  const auto n = static_cast<std::size_t>(length);
  const std::size_t bound = libdeflate_zlib_compress_bound(compressor, n);
  auto* out = static_cast<unsigned char*>(stb_malloc(bound));
  if (!out) return nullptr;
  const std::size_t size = libdeflate_zlib_compress(compressor, data, n, out, bound);
  if (size == 0) {  // cannot happen with the bound, but stb must not get a half stream
    stb_free(out);
    return nullptr;
  }
  *out_length = static_cast<int>(size);
  return out;
}

}  // namespace detail
}  // namespace toptrace::media

// stb's own symbols stay private to this file (STB_*_STATIC), so its globals are ours alone.
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_STATIC
#define STBIW_MALLOC(size) toptrace::media::detail::stb_malloc(size)
#define STBIW_FREE(p) toptrace::media::detail::stb_free(p)
#define STBIW_REALLOC_SIZED(p, old_size, size) \
  toptrace::media::detail::stb_realloc(p, old_size, size)
#define STBIW_ZLIB_COMPRESS toptrace::media::detail::zlib_compress
#define STBIW_CRC32(buffer, length) libdeflate_crc32(0, buffer, static_cast<std::size_t>(length))
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace toptrace::media {
namespace {

// stb_image_write takes its row filter from a global, stbi_write_force_png_filter (static to
// this file). It is set here, once, before the first encode and never again, so the encoder
// threads only read it. Filter 0 ("none"): on rendered frames — large flat areas, anti-aliased
// edges — it gives smaller files than stb's per-row choice among the five filters, in a tenth
// of the time (docs/performance.md).
void use_no_row_filter() {
  static const bool once = [] {
    stbi_write_force_png_filter = 0;
    return true;
  }();
  (void)once;
}

// Makes `context` the one stb's hooks use on this thread, for one encode.
class EncodingOn {
 public:
  explicit EncodingOn(PngEncoder::Context& context) : saved_(detail::encoding) {
    detail::encoding = &context;
  }
  ~EncodingOn() { detail::encoding = saved_; }
  EncodingOn(const EncodingOn&) = delete;
  EncodingOn& operator=(const EncodingOn&) = delete;

 private:
  PngEncoder::Context* saved_;
};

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

PngEncoder::PngEncoder() : context_(std::make_unique<Context>()) {
  context_->compressor.reset(libdeflate_alloc_compressor(kDeflateLevel));
  if (!context_->compressor) throw RuntimeError("out of memory for the PNG compressor");
}

PngEncoder::~PngEncoder() = default;

std::vector<std::uint8_t> PngEncoder::encode(const Image& image) {
  if (image.width <= 0 || image.height <= 0)
    throw RuntimeError("cannot encode an empty image as PNG");
  use_no_row_filter();
  const EncodingOn guard(*context_);
  int size = 0;
  const std::unique_ptr<unsigned char, decltype(&detail::stb_free)> png(
      stbi_write_png_to_mem(image.rgba.data(), image.width * 4, image.width, image.height, 4,
                            &size),
      &detail::stb_free);
  if (!png) throw RuntimeError("out of memory encoding a PNG");
  return {png.get(), png.get() + size};
}

std::vector<std::uint8_t> encode_png(const Image& image) {
  return PngEncoder().encode(image);
}

void write_png_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& png,
                     const std::filesystem::path& root) {
  AtomicFile file = make_atomic_file(path, root);
  file.write(png.data(), png.size());  // names the file and the reason (a full disk) on failure
  file.commit();
}

void write_png(const std::filesystem::path& path, const Image& image,
               const std::filesystem::path& root) {
  if (image.width <= 0 || image.height <= 0)
    throw RuntimeError("cannot write an empty image to " + path.string());
  write_png_bytes(path, encode_png(image), root);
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
  // The largest PNG of the pixel limit, stored without compression, is 4 bytes a pixel and a
  // little: anything larger is not one toptrace reads.
  constexpr std::size_t kMaxPngFileBytes =
      std::size_t{4} * static_cast<std::size_t>(kMaxPngPixels) + (std::size_t{16} << 20);
  const std::string bytes = read_input_file(path, kMaxPngFileBytes, "PNG");
  return decode_png(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
                    path.string());
}

std::uint64_t png_memory_bytes(int width, int height) {
  return static_cast<std::uint64_t>(5.0 * width * height);
}

}  // namespace toptrace::media
