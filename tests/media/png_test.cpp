// The PNG writer (stb_image_write + libdeflate): what it writes decodes to the same pixels, the
// same pixels give the same bytes, and the file is what the format says (checked here with a
// CRC-32 of our own and libdeflate's inflater, independently of stb).
#include "media/png.hpp"

#include <gtest/gtest.h>
#include <libdeflate.h>

#include <array>
#include <cstring>
#include <future>
#include <random>
#include <string>

#include "file_size_limit.hpp"
#include "synthetic_frames.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::media {
namespace {

using testing::moving_disc_frame;
using toptrace::testing::TempDir;

// A frame with every kind of alpha: opaque, see-through (with colour left under alpha 0, which a
// PNG must keep too), and every partial value, over random colours.
Image with_transparency(int w, int h, std::uint32_t seed) {
  Image image = moving_disc_frame(w, h, 3);
  std::mt19937 random(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      if (y < h / 3) continue;  // opaque band
      if (y < 2 * h / 3) {      // alpha 0 with colour under it
        p[3] = 0;
        p[0] = static_cast<std::uint8_t>(random());
      } else {
        p[3] = static_cast<std::uint8_t>((x + y) % 256);  // every partial value
      }
    }
  return image;
}

std::uint32_t big_endian(const std::uint8_t* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}

// CRC-32 (ISO 3309, as PNG uses it), bit by bit: slow and obviously right.
std::uint32_t crc32_bitwise(const std::uint8_t* data, std::size_t n) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int b = 0; b < 8; ++b) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

struct Chunk {
  std::string type;
  std::vector<std::uint8_t> data;
  bool crc_ok = false;
};

std::vector<Chunk> chunks_of(const std::vector<std::uint8_t>& png) {
  static constexpr std::array<std::uint8_t, 8> kSignature = {137, 80, 78, 71, 13, 10, 26, 10};
  EXPECT_TRUE(png.size() > 8 && std::equal(kSignature.begin(), kSignature.end(), png.begin()));
  std::vector<Chunk> chunks;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t length = big_endian(&png[at]);
    EXPECT_LE(at + 12 + length, png.size());
    if (at + 12 + length > png.size()) break;
    Chunk c;
    c.type.assign(reinterpret_cast<const char*>(&png[at + 4]), 4);
    c.data.assign(png.begin() + static_cast<std::ptrdiff_t>(at + 8),
                  png.begin() + static_cast<std::ptrdiff_t>(at + 8 + length));
    c.crc_ok = crc32_bitwise(&png[at + 4], length + 4) == big_endian(&png[at + 8 + length]);
    chunks.push_back(std::move(c));
    at += 12 + length;
  }
  return chunks;
}

TEST(Png, WrittenFileDecodesToTheSamePixelsTransparencyIncluded) {
  TempDir dir;
  for (const Image& image : {moving_disc_frame(320, 240, 5), with_transparency(97, 61, 3),
                             Image(1, 1), with_transparency(1280, 720, 9)}) {
    const auto path = dir / "image.png";
    write_png(path, image);
    const Image back = read_png(path);
    EXPECT_EQ(back.width, image.width);
    EXPECT_EQ(back.height, image.height);
    EXPECT_TRUE(back.rgba == image.rgba) << image.width << "x" << image.height;
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"image.png"});  // no temporary left
}

TEST(Png, FileIsRgba8WithValidChunksAndNoRowFilter) {
  const Image image = with_transparency(160, 90, 1);
  const std::vector<std::uint8_t> png = encode_png(image);
  const std::vector<Chunk> chunks = chunks_of(png);
  ASSERT_EQ(chunks.size(), 3u);
  EXPECT_EQ(chunks[0].type, "IHDR");
  EXPECT_EQ(chunks[1].type, "IDAT");
  EXPECT_EQ(chunks[2].type, "IEND");
  for (const Chunk& c : chunks) EXPECT_TRUE(c.crc_ok) << c.type << " has a wrong CRC";
  const std::vector<std::uint8_t>& ihdr = chunks[0].data;
  ASSERT_EQ(ihdr.size(), 13u);
  EXPECT_EQ(big_endian(&ihdr[0]), 160u);
  EXPECT_EQ(big_endian(&ihdr[4]), 90u);
  EXPECT_EQ(ihdr[8], 8);   // bit depth
  EXPECT_EQ(ihdr[9], 6);   // colour type RGBA
  EXPECT_EQ(ihdr[12], 0);  // not interlaced

  // Inflated (zlib, adler-32 checked by libdeflate): each row is its filter byte, 0 ("none"),
  // then the row's pixels as they are.
  const std::vector<std::uint8_t>& idat = chunks[1].data;
  const std::size_t row = 160 * 4 + 1;
  std::vector<std::uint8_t> raw(row * 90);
  std::unique_ptr<libdeflate_decompressor, decltype(&libdeflate_free_decompressor)> inflater(
      libdeflate_alloc_decompressor(), &libdeflate_free_decompressor);
  std::size_t got = 0;
  ASSERT_EQ(libdeflate_zlib_decompress(inflater.get(), idat.data(), idat.size(), raw.data(),
                                       raw.size(), &got),
            LIBDEFLATE_SUCCESS);
  ASSERT_EQ(got, raw.size());
  for (int y = 0; y < 90; ++y) {
    EXPECT_EQ(raw[y * row], 0) << "row " << y;
    EXPECT_EQ(std::memcmp(&raw[y * row + 1], image.pixel(0, y), row - 1), 0) << "row " << y;
  }
}

TEST(Png, SamePixelsGiveTheSameBytesInAnyEncoderAndThread) {
  const Image a = with_transparency(320, 240, 4), b = moving_disc_frame(640, 360, 2);
  const std::vector<std::uint8_t> a_once = encode_png(a), b_once = encode_png(b);
  // One encoder reused across sizes (its working memory grows and is reused) ...
  PngEncoder encoder;
  EXPECT_EQ(encoder.encode(b), b_once);
  EXPECT_EQ(encoder.encode(a), a_once);
  EXPECT_EQ(encoder.encode(b), b_once);
  // ... and on other threads at the same time.
  auto on_thread = [](const Image& image) {
    return std::async(std::launch::async, [&image] {
      PngEncoder own;
      std::vector<std::uint8_t> last;
      for (int i = 0; i < 3; ++i) last = own.encode(image);
      return last;
    });
  };
  auto fa = on_thread(a), fb = on_thread(b);
  EXPECT_EQ(fa.get(), a_once);
  EXPECT_EQ(fb.get(), b_once);
  // One changed pixel changes the bytes: the comparison above can fail.
  Image changed = a;
  changed.pixel(7, 7)[1] ^= 1;
  EXPECT_NE(encode_png(changed), a_once);
}

TEST(Png, CompressesARenderedLookingFrame) {
  // White background, thin anti-aliased curves and a few discs: like a 720p render, which comes
  // to ~110 kB (2.9 % of its 3.7 MB of pixels; docs/performance.md).
  const Image figure = testing::trace_figure(1280, 720);
  const std::size_t size = encode_png(figure).size();
  EXPECT_LT(size, figure.rgba.size() / 20);
}

TEST(Png, EmptyImageIsRefused) {
  TempDir dir;
  EXPECT_THROW(encode_png(Image()), RuntimeError);
  EXPECT_THROW(write_png(dir / "empty.png", Image()), RuntimeError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Png, MissingFolderIsAnErrorNamingTheFile) {
  TempDir dir;
  const auto path = dir / "missing" / "still.png";
  try {
    write_png(path, moving_disc_frame(32, 32, 0));
    FAIL() << "wrote into a missing folder";
  } catch (const InputError& e) {  // the folder is the user's to make: bad input, exit 2
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Png, FullDiskLeavesNothingAtThePath) {
  TempDir dir;
  const auto path = dir / "big.png";
  // Unit noise does not compress: far more than the 16 kB the disk has left.
  const Image noisy = testing::with_unit_noise(moving_disc_frame(320, 240, 1), 5);
  std::string message;
  {
    testing::FileSizeLimit limit(16 * 1024);
    try {
      write_png(path, noisy);
    } catch (const RuntimeError& e) {
      message = e.what();
    }
  }
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Png, ReplacesAnExistingFileWhole) {
  TempDir dir;
  const auto path = dir / "still.png";
  write_png(path, moving_disc_frame(64, 48, 0));
  const Image second = with_transparency(64, 48, 2);
  write_png(path, second);
  EXPECT_TRUE(read_png(path).rgba == second.rgba);
  const std::vector<std::uint8_t> expected = encode_png(second);
  EXPECT_EQ(toptrace::testing::read_file(path), std::string(expected.begin(), expected.end()));
}

}  // namespace
}  // namespace toptrace::media
