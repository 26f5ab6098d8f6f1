#include "media/png.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include "util/atomic_file.hpp"
#include "util/error.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace toptrace::media {

void write_png(const std::filesystem::path& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0)
    throw RuntimeError("cannot write an empty image to " + path.string());
  AtomicFile file(path);
  const int ok = stbi_write_png(file.temp_path().c_str(), image.width, image.height, 4,
                                image.rgba.data(), image.width * 4);
  if (!ok) throw RuntimeError("cannot write PNG " + path.string());
  file.commit();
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
