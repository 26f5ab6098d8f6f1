#pragma once
// PNG files via stb_image_write / stb_image.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "util/image.hpp"

namespace toptrace::media {

// Writes `image` as an RGBA PNG, through a temporary file renamed into place.
// Throws RuntimeError when the file cannot be written.
void write_png(const std::filesystem::path& path, const Image& image);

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

}  // namespace toptrace::media
