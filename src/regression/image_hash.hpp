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
// A bit is *sure* when the two values it compares differ by more than a dead zone (dHash:
// kDhashDeadZone levels between neighbouring cells; pHash: kPhashDeadZone between a coefficient
// and the median); else noise no one can see decides it (±1 level on every pixel of a flat white
// still flipped 18 of 64 dHash bits, one coin toss per cell pair). Distances count only the
// bits that differ where the picture under test is sure (perceptual_distance), so imperceptible
// noise moves them by nothing, and a change anyone sees, which moves cell means by more, still
// counts.
// Bit order (both): row-major (v or r outer), the first bit is the most significant, printed
// as 16 lowercase hex digits. This follows Python imagehash's phash/dhash except for the
// resize filter (imagehash uses Lanczos) and the white background, so values differ from it.
#include <cstdint>
#include <string>
#include <string_view>

#include "util/image.hpp"

namespace toptrace::regression {

struct ImageHashes {
  std::string sha256;  // 64 lowercase hex digits
  std::uint64_t phash = 0;
  std::uint64_t dhash = 0;
  // The sure bits of each hash (see above); all bits for hashes known only by their value.
  std::uint64_t phash_sure = ~std::uint64_t{0};
  std::uint64_t dhash_sure = ~std::uint64_t{0};
};

// Grey levels (0..255) within which two compared values count as near-equal: 2.7x and 2.2x the
// most that ±1 or ±2 levels of random noise (clamped at 0 and 255) moved a compared value on
// pictures of 160x120 to 1280x720 in image_hash_test.cpp
// (PerceptualHash.NoiseMovesEveryComparedValueByFarLessThanTheDeadZone): 0.56 levels for a dHash
// cell difference (the clamp at white shifts white cells by ~0.6 and shapes not at all), 0.036
// for a pHash coefficient's distance from the median (the DC term, the mean grey, is never near
// the median); 0.77 and 0.068 on a 64x48 picture. Noise cannot carry a value across zero and
// out of its zone, so it moves no counted bit, while a mirrored, shifted or recoloured picture
// still differs in 8 to 52 of them (PerceptualHash.MirroredRecolouredShiftedOrMissingContentIsFar)
// and the thumbnail check sees finer changes.
inline constexpr double kDhashDeadZone = 1.5;
inline constexpr double kPhashDeadZone = 0.08;

// All three hashes (one grey conversion for both perceptual ones). Throws InputError on an
// empty image or one whose rgba size is not width*height*4.
ImageHashes hash_image(const Image& image);

// SHA-256 of the RGBA bytes (media/sha256.hpp), 64 lowercase hex digits.
std::string pixel_sha256(const Image& image);
std::uint64_t phash(const Image& image);
std::uint64_t dhash(const Image& image);

// 16 lowercase hex digits, most significant first.
std::string hash_hex(std::uint64_t hash);
// Reads 16 hex digits (either case). Throws InputError naming `text` otherwise.
std::uint64_t parse_hash_hex(std::string_view text);
// Number of differing bits, 0..64.
int hamming_distance(std::uint64_t a, std::uint64_t b);
// The bits of `result` and `baseline` that differ where `result_sure` holds: the distance of a
// picture (whose sure bits are known) from a baseline known by its hash.
int perceptual_distance(std::uint64_t result, std::uint64_t result_sure, std::uint64_t baseline);

}  // namespace toptrace::regression
