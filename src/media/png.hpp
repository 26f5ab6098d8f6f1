#pragma once
// PNG files via stb_image_write (with libdeflate as its compressor) / stb_image.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "util/image.hpp"

namespace toptrace::media {

// Encodes RGBA PNGs: stb_image_write's encoder with no row filter and libdeflate at level 1,
// both chosen by measurement on rendered frames (docs/performance.md). The same pixels give the
// same bytes, on any thread and in any encoder. An encoder keeps its compressor and stb's
// working memory (one frame's size) from one image to the next, so a sequence of frames touches
// no fresh pages (a fresh 720p buffer costs ~900 page faults). One encoder per thread.
class PngEncoder {
 public:
  PngEncoder();
  ~PngEncoder();
  PngEncoder(const PngEncoder&) = delete;
  PngEncoder& operator=(const PngEncoder&) = delete;

  // The PNG file's bytes. Throws RuntimeError for an empty image or when memory runs out.
  std::vector<std::uint8_t> encode(const Image& image);

  struct Context;  // compressor and working memory (png.cpp)

 private:
  std::unique_ptr<Context> context_;
};

// PngEncoder().encode(image): for a single image.
std::vector<std::uint8_t> encode_png(const Image& image);

// Writes bytes from encode_png() to `path` through a temporary file renamed into place, so the
// path holds a whole PNG or nothing. Throws InputError naming the file when it cannot be created
// (its folder is missing; a folder or, confined, a link is in the way), RuntimeError with the
// reason when writing fails (a full disk).
// With `root`, confined to that output folder (AtomicFile): no symbolic link inside it is followed.
void write_png_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& png,
                     const std::filesystem::path& root = {});

// encode_png() + write_png_bytes().
void write_png(const std::filesystem::path& path, const Image& image,
               const std::filesystem::path& root = {});

// The largest PNG read, in pixels (8192 x 8192): a few hundred bytes of PNG can claim an image
// of 2^48 pixels, and decoding one that large would exhaust memory.
inline constexpr std::int64_t kMaxPngPixels = std::int64_t{1} << 26;

// Reads any PNG as RGBA8, rows top-down. Throws InputError naming the file when it cannot: not
// a PNG, corrupt or truncated, or over kMaxPngPixels.
Image read_png(const std::filesystem::path& path);

// The same for a PNG already in memory; `name` stands for the file in messages. `max_pixels`
// below kMaxPngPixels lets the fuzz target refuse large claims early and run faster.
Image decode_png(std::span<const std::uint8_t> bytes, const std::string& name,
                 std::int64_t max_pixels = kMaxPngPixels);

// The most memory encode_png() holds beyond the image (filtered rows, libdeflate's state, the
// compressed bytes): ~4 bytes a pixel measured, 5 counted.
std::uint64_t png_memory_bytes(int width, int height);

}  // namespace toptrace::media
