#pragma once
// Image hashes for regression tests: an exact one and two perceptual ones.
//
// sha256  SHA-256 (OpenSSL EVP) of the decoded pixels exactly as Image holds them: RGBA8,
//         rows top-down, no padding, width*height*4 bytes, no header (the size is not
//         hashed: report it beside the hash). Independent of how a PNG was compressed.
//
// Both perceptual hashes start from the same grey image:
//   grey    composite over white with straight (non-premultiplied) alpha, then Rec. 601
//           luma on the 0..255 values, no gamma:  c' = c*a/255 + 255*(1 - a/255),
//           Y = 0.299 R' + 0.587 G' + 0.114 B' (computed in integers, then double).
//   resize  box filter = exact area averaging: each output pixel is the mean of the input
//           area it covers, fractional edge pixels weighted by the covered fraction.
// phash   grey resized to 32x32; 2-D DCT-II, X_u = (1/32) sum_n x_n cos(pi u (2n+1) / 64) per
//         axis; the 8x8 lowest frequencies D[v][u], v, u = 0..7, DC included; median m of
//         those 64 values (mean of the 32nd and 33rd smallest); bit = D[v][u] > m + 1e-6.
// dhash   grey resized to 9 wide x 8 high; bit = G[r][c+1] > G[r][c] + 1e-6 (right brighter
//         than left), r, c = 0..7.
// The 1e-6 (grey levels) makes ties exact: a uniform area gives 0 bits, not rounding noise.
// Bit order (both): row-major (v or r outer), the first bit is the most significant, printed
// as 16 lowercase hex digits. This follows Python imagehash's phash/dhash except for the
// resize filter (imagehash uses Lanczos) and the white background, so values differ from it.
#include <cstdint>
#include <string>
#include <string_view>

#include "util/image.hpp"

namespace toptrace::media {

struct ImageHashes {
  std::string sha256;  // 64 lowercase hex digits
  std::uint64_t phash = 0;
  std::uint64_t dhash = 0;
};

// All three hashes (one grey conversion for both perceptual ones). Throws InputError on an
// empty image or one whose rgba size is not width*height*4.
ImageHashes hash_image(const Image& image);

std::string pixel_sha256(const Image& image);  // of the RGBA bytes
// SHA-256 of any bytes, 64 lowercase hex digits.
std::string sha256_hex(std::string_view bytes);
std::uint64_t phash(const Image& image);
std::uint64_t dhash(const Image& image);

// 16 lowercase hex digits, most significant first.
std::string hash_hex(std::uint64_t hash);
// Reads 16 hex digits (either case). Throws InputError naming `text` otherwise.
std::uint64_t parse_hash_hex(std::string_view text);
// Number of differing bits, 0..64.
int hamming_distance(std::uint64_t a, std::uint64_t b);

}  // namespace toptrace::media
