#include "render/side_by_side_renderer.hpp"

#include <algorithm>
#include <string>

#include "util/error.hpp"

namespace toptrace::render {
namespace {

const options::RenderOptions& checked(const options::RenderOptions& left,
                                      const options::RenderOptions& right) {
  require_input(left.height == right.height,
                "side by side: the two halves must be equally high (found " +
                    std::to_string(left.height) + " and " + std::to_string(right.height) + " px)");
  return left;
}

// `part` copied into `whole` with its top-left corner at column x.
void paste(Image& whole, const Image& part, int x) {
  const std::size_t row = static_cast<std::size_t>(part.width) * 4;
  for (int y = 0; y < part.height && y < whole.height; ++y)
    std::copy_n(part.pixel(0, y), row, whole.pixel(x, y));
}

}  // namespace

SideBySideRenderer::SideBySideRenderer(const options::RenderOptions& left,
                                       const options::RenderOptions& right)
    : left_(checked(left, right)), right_(right) {}

Image SideBySideRenderer::render(const viz::FrameScene& left, const viz::FrameScene& right) {
  Image image;
  render_into(left, right, image);
  return image;
}

void SideBySideRenderer::render_into(const viz::FrameScene& left, const viz::FrameScene& right,
                                     Image& image) {
  left_.render_into(left, left_half_);
  right_.render_into(right, right_half_);
  const int width = left_half_.width + right_half_.width, height = left_half_.height;
  if (image.width != width || image.height != height) image = Image(width, height);
  paste(image, left_half_, 0);
  paste(image, right_half_, left_half_.width);
}

}  // namespace toptrace::render
