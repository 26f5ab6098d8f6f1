#pragma once
// RGBA8 frames to the planar YUV 4:2:0 that the MP4 carries: BT.709, limited range (Y 16..235,
// Cb and Cr 16..240), alpha ignored. libswscale took 17-27 ms a 3840x2160 frame here whatever its
// flags (docs/performance.md); this takes ~7 ms, in 16-bit fixed point within 0.53 of a level of
// the exact values. Each Cb/Cr sample is the average of its 2 × 2 pixels (centre sited, as the
// MP4 is tagged).
#include <cstdint>

namespace toptrace::media {

struct Yuv420Planes {
  std::uint8_t* y;
  std::uint8_t* u;
  std::uint8_t* v;
  int y_stride, u_stride, v_stride;  // bytes per row
};

// `rgba`: height rows of width pixels, `stride` bytes apart (negative: bottom-up rows). Width and
// height must be even (checked by the callers: H.264 yuv420p needs it).
void rgba_to_yuv420_bt709(const std::uint8_t* rgba, int width, int height, int stride,
                          const Yuv420Planes& out);

}  // namespace toptrace::media
