#include "media/png.hpp"

#include <libdeflate.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

#include "util/atomic_file.hpp"
#include "util/error.hpp"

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

void write_png_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& png) {
  AtomicFile file(path);
  const auto fail = [&](int error) {
    throw RuntimeError("cannot write PNG " + path.string() + ": " +
                       std::generic_category().message(error));
  };
  std::FILE* raw = std::fopen(file.temp_path().c_str(), "wb");
  if (!raw) fail(errno);
  std::unique_ptr<std::FILE, decltype(&std::fclose)> out(raw, &std::fclose);
  if (std::fwrite(png.data(), 1, png.size(), out.get()) != png.size()) fail(errno);
  if (std::fclose(out.release()) != 0) fail(errno);  // a full disk shows here at the latest
  file.commit();
}

void write_png(const std::filesystem::path& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0)
    throw RuntimeError("cannot write an empty image to " + path.string());
  write_png_bytes(path, encode_png(image));
}

Image read_png(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> data(
      stbi_load(path.c_str(), &w, &h, &channels, 4), &stbi_image_free);
  if (!data) {
    throw InputError(path.string() + ": cannot read PNG: " + std::string(stbi_failure_reason()));
  }
  Image image(w, h);
  std::copy(data.get(), data.get() + image.rgba.size(), image.rgba.begin());
  return image;
}

}  // namespace toptrace::media
