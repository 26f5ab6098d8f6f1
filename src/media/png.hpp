#pragma once
// PNG files via stb_image_write / stb_image.
#include <filesystem>

#include "util/image.hpp"

namespace toptrace::media {

// Writes `image` as an RGBA PNG, through a temporary file renamed into place.
// Throws RuntimeError when the file cannot be written.
void write_png(const std::filesystem::path& path, const Image& image);

// Reads any PNG as RGBA8, rows top-down. Throws InputError naming the file when it cannot.
Image read_png(const std::filesystem::path& path);

}  // namespace toptrace::media
