#pragma once
// SHA-256 (OpenSSL EVP) of bytes: a render's id in its segments' tags (mp4_segments.hpp), and
// the pixel hashes of the regression layer (regression/image_hash.hpp).
#include <string>
#include <string_view>

namespace toptrace::media {

// SHA-256 of any bytes, 64 lowercase hex digits. RuntimeError when OpenSSL fails.
std::string sha256_hex(std::string_view bytes);

}  // namespace toptrace::media
