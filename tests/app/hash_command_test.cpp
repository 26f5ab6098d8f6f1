// `toptrace hash`: output against the library functions, errors, and CLI parsing.
#include "app/hash_command.hpp"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/command_cli.hpp"
#include "media/png.hpp"
#include "regression/image_hash.hpp"
#include "synthetic_frames.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::app {
namespace {

using toptrace::testing::TempDir;

HashOptions hash_options(std::vector<std::string> images, std::string format = "text",
                         bool compare = false, std::string diff_png = "") {
  HashOptions options;
  options.images = std::move(images);
  options.format = std::move(format);
  options.compare = compare;
  options.diff_png = std::move(diff_png);
  return options;
}

std::string run(const HashOptions& options) {
  std::ostringstream out;
  run_hash(options, out);
  return out.str();
}

TEST(HashCommand, TextLinePerImageWithHashesOfTheDecodedPixels) {
  TempDir dir;
  const auto a = (dir / "a.png").string(), b = (dir / "b.png").string();
  media::write_png(a, media::testing::moving_disc_frame(64, 48, 0));
  media::write_png(b, media::testing::trace_figure(80, 60));
  const std::string text = run(hash_options({a, b}));
  for (const auto& path : {a, b}) {
    const Image image = media::read_png(path);
    const regression::ImageHashes h = regression::hash_image(image);
    const std::string line = "sha256:" + h.sha256 + " phash:" + regression::hash_hex(h.phash) +
                             " dhash:" + regression::hash_hex(h.dhash) +
                             " size:" + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + "  " + path + "\n";
    EXPECT_NE(text.find(line), std::string::npos) << text;
  }
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
}

TEST(HashCommand, JsonListsEveryImage) {
  TempDir dir;
  const auto a = (dir / "a \"quoted\".png").string();
  media::write_png(a, media::testing::moving_disc_frame(64, 48, 0));
  const regression::ImageHashes h = regression::hash_image(media::read_png(a));
  const nlohmann::json json = nlohmann::json::parse(run(hash_options({a}, "json")));
  ASSERT_TRUE(json.is_array());
  ASSERT_EQ(json.size(), 1u);
  EXPECT_EQ(json[0].at("file"), a);  // the quotes survive the round trip
  EXPECT_EQ(json[0].at("sha256"), h.sha256);
  EXPECT_EQ(json[0].at("phash"), regression::hash_hex(h.phash));
  EXPECT_EQ(json[0].at("dhash"), regression::hash_hex(h.dhash));
  EXPECT_EQ(json[0].at("width"), 64);
  EXPECT_EQ(json[0].at("height"), 48);
}

TEST(HashCommand, CompareReportsDistancesAndExactPixelCounts) {
  TempDir dir;
  const Image base = media::testing::trace_figure(64, 48);
  Image changed = base;
  for (int x = 0; x < 10; ++x) changed.pixel(x, 0)[1] = 0;  // 10 white pixels lose green
  const auto a = (dir / "a.png").string(), b = (dir / "b.png").string(),
             diff = (dir / "diff.png").string();
  media::write_png(a, base);
  media::write_png(b, changed);
  const std::string text = run(hash_options({a, b}, "text", true, diff));
  EXPECT_NE(text.find("identical pixels: no\n"), std::string::npos) << text;
  EXPECT_NE(text.find("max channel difference: 255 levels\n"), std::string::npos) << text;
  EXPECT_NE(text.find("pixels over threshold 8: 10 of 3072 (0.326%)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("phash distance: "), std::string::npos);
  const Image d = media::read_png(diff);
  EXPECT_EQ(d.pixel(0, 0)[0], 255);
  EXPECT_EQ(d.pixel(0, 0)[1], 0);
  EXPECT_EQ(d.pixel(10, 0)[1], 255);  // white, unchanged: faded white stays white
  const nlohmann::json same = nlohmann::json::parse(run(hash_options({a, a}, "json", true)));
  EXPECT_EQ(same.at("identical"), true);
  EXPECT_EQ(same.at("phash_distance"), 0);
  EXPECT_EQ(same.at("dhash_distance"), 0);
  EXPECT_EQ(same.at("max_abs_diff"), 0);
  EXPECT_EQ(same.at("rms"), 0.0);
  EXPECT_EQ(same.at("threshold"), 8);
  EXPECT_EQ(same.at("pixels_over"), 0);
  EXPECT_EQ(same.at("golden_pass"), true);
  const nlohmann::json changed_json =
      nlohmann::json::parse(run(hash_options({a, b}, "json", true)));
  EXPECT_EQ(changed_json.at("identical"), false);
  EXPECT_EQ(changed_json.at("max_abs_diff"), 255);
  EXPECT_EQ(changed_json.at("pixels_over"), 10);
  EXPECT_EQ(changed_json.at("pixels"), 3072);
}

TEST(HashCommand, BadInputIsAnInputErrorNamingTheProblem) {
  TempDir dir;
  const auto a = (dir / "a.png").string(), b = (dir / "b.png").string();
  media::write_png(a, Image(4, 4));
  media::write_png(b, Image(4, 5));
  const auto missing = (dir / "missing.png").string();
  try {
    run(hash_options({missing}));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  try {
    run(hash_options({a, b, a}, "text", true));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "hash --compare needs exactly two images, got 3");
  }
  try {
    run(hash_options({a, b}, "text", true));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(4x4) with " + b + " (4x5): sizes differ"),
              std::string::npos)
        << e.what();
  }
}

TEST(HashCommand, RegistersWithCli11) {
  TempDir dir;
  const auto a = (dir / "a.png").string();
  media::write_png(a, media::testing::moving_disc_frame(32, 32, 0));
  CLI::App root;
  add_command<HashCommand>(root);
  std::ostringstream captured;
  auto* old = std::cout.rdbuf(captured.rdbuf());
  const char* argv[] = {"toptrace", "hash", a.c_str(), "--format", "json"};
  root.parse(5, argv);
  std::cout.rdbuf(old);
  EXPECT_NE(captured.str().find("\"sha256\": \""), std::string::npos) << captured.str();

  CLI::App bad;
  add_command<HashCommand>(bad);
  const char* xml[] = {"toptrace", "hash", a.c_str(), "--format", "xml"};
  EXPECT_THROW(bad.parse(5, xml), CLI::ParseError);
}

}  // namespace
}  // namespace toptrace::app
