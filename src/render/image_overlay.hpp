#pragma once
// Pictures laid over a finished frame (viz::ImageOverlay: an inset chart), straight alpha "over".
#include "util/image.hpp"
#include "viz/frame_scene.hpp"

namespace toptrace::render {

// Each of scene.images at its anchored place, clipped to the image.
void draw_image_overlays(Image& image, const viz::FrameScene& scene);

}  // namespace toptrace::render
