#pragma once
// Helpers of the plot tests: a scratch folder, PNG decoding, external tools, pixel predicates.
#include <cairo.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "temp_dir.hpp"
#include "util/image.hpp"

namespace toptrace::plot::testing {

// The shared scratch folder (tests/testing/temp_dir.hpp).
using TempDir = toptrace::testing::TempDir;

// Decodes PNG bytes with cairo into straight RGBA (opaque images: the bytes as they are).
inline Image decode_png(const std::string& bytes) {
  struct Reader {
    const std::string* bytes;
    std::size_t pos = 0;
  } reader{&bytes};
  auto read = [](void* closure, unsigned char* data, unsigned int length) {
    auto* r = static_cast<Reader*>(closure);
    if (r->pos + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
    std::copy_n(r->bytes->data() + r->pos, length, data);
    r->pos += length;
    return CAIRO_STATUS_SUCCESS;
  };
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read, &reader);
  Image image;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    image = Image(cairo_image_surface_get_width(s), cairo_image_surface_get_height(s));
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        std::uint32_t p;
        std::copy_n(data + y * stride + 4 * x, 4, reinterpret_cast<unsigned char*>(&p));
        std::uint8_t* o = image.pixel(x, y);
        o[0] = (p >> 16) & 0xff, o[1] = (p >> 8) & 0xff, o[2] = p & 0xff, o[3] = p >> 24;
      }
  }
  cairo_surface_destroy(s);
  return image;
}

// True when `tool` is on PATH.
inline bool have_tool(const std::string& tool) {
  return std::system(("command -v " + tool + " > /dev/null 2>&1").c_str()) == 0;
}

// The standard output of a shell command (and its exit status through `status`).
inline std::string run(const std::string& command, int* status = nullptr) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int rc = ::pclose(pipe);
  if (status) *status = rc;
  return out;
}

// Luma (Rec. 601) of a pixel composited over white, 0 … 255.
inline double luma(const Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  const double a = p[3] / 255.0;
  auto over_white = [a](double c) { return c * a + 255.0 * (1.0 - a); };
  return 0.299 * over_white(p[0]) + 0.587 * over_white(p[1]) + 0.114 * over_white(p[2]);
}
inline bool is_white(const Image& image, int x, int y) {
  return luma(image, x, y) > 250.0;
}
inline bool is_dark(const Image& image, int x, int y) {
  return luma(image, x, y) < 128.0;
}

}  // namespace toptrace::plot::testing
