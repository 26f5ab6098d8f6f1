// index.html in a real browser: headless Chromium (Debian's `chromium`, which the install script
// installs) opens the page from its folder, and every image must have decoded and every video
// must play (decode frames) and report its duration. Skips, saying why, only where
// Chromium is not installed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "figure_set_files.hpp"
#include "headless_chromium.hpp"
#include "temp_dir.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;

// A page of our own that loads index.html in a frame (file:// pages may read each other with
// --allow-file-access-from-files); `window.probe` resolves to what it found.
std::string probe_page(const fs::path& index) {
  return R"(<!doctype html><html><body>
<iframe id="page" src="file://)" +
         index.string() + R"(" width="1200" height="900"></iframe>
<script>
window.probe = new Promise((resolve) => {
  const frame = document.getElementById('page');
  const inspect = async () => {
    const doc = frame.contentDocument;
    if (!doc) return 'RESULT no access to the page\nEND';
    const imgs = [...doc.images];
    await Promise.all(imgs.map(i => i.complete ? Promise.resolve()
        : new Promise(r => { i.onload = r; i.onerror = r; })));
    const vids = [...doc.querySelectorAll('video')];
    vids.forEach(v => { v.muted = true; v.play().catch(() => {}); });  // playing = decoding
    await Promise.all(vids.map(v => v.readyState >= 2 ? Promise.resolve()
        : new Promise(r => { v.onplaying = r; v.onerror = r; })));
    const lines = imgs.map(i => 'IMG ' + i.getAttribute('src') + ' ' + i.naturalWidth + ' ' +
                                i.naturalHeight);
    vids.forEach(v => lines.push('VIDEO ' + v.getAttribute('src') + ' ' + v.duration + ' ' +
        v.readyState + ' ' + (v.error ? v.error.code : 0)));
    return 'RESULT\n' + lines.join('\n') + '\nEND';
  };
  // The frame may have loaded before this script ran (its first document is about:blank).
  const doc = frame.contentDocument;
  if (doc && doc.URL.startsWith('file:') && doc.readyState === 'complete')
    inspect().then(resolve);
  else frame.addEventListener('load', () => inspect().then(resolve));
});
</script></body></html>)";
}

TEST(FigurePage, ChromiumDecodesEveryImageAndVideo) {
  const std::string browser = toptrace::testing::chromium_binary();
  if (browser.empty())
    GTEST_SKIP() << "Chromium is not installed (Debian package chromium, which "
                    "scripts/install-deps.sh test installs); the page was not opened in a browser";
  const toptrace::testing::TempDir dir("figure-page");
  const fs::path probe =
      dir.write("probe.html", probe_page(fs::absolute(testing::set_dir() / "index.html")));
  const auto found =
      toptrace::testing::probe_page(browser, probe, dir.path() / "profile", "window.probe");
  ASSERT_TRUE(found.ok) << found.error;
  const auto begin = found.value.find("RESULT"), end = found.value.find("END", begin);
  ASSERT_NE(begin, std::string::npos) << found.value;
  const std::string result = found.value.substr(begin, end - begin);
  int images = 0, videos = 0;
  const std::regex image(R"(IMG (\S+) (\d+) (\d+))"), video(R"(VIDEO (\S+) (\S+) (\d) (\d))");
  for (auto it = std::sregex_iterator(result.begin(), result.end(), image);
       it != std::sregex_iterator(); ++it) {
    ++images;
    EXPECT_GT(std::stoi((*it)[2]), 0) << (*it)[1] << " did not decode";
    EXPECT_GT(std::stoi((*it)[3]), 0) << (*it)[1] << " did not decode";
  }
  for (auto it = std::sregex_iterator(result.begin(), result.end(), video);
       it != std::sregex_iterator(); ++it) {
    ++videos;
    EXPECT_EQ((*it)[4], "0") << (*it)[1] << ": media error";
    EXPECT_GE(std::stoi((*it)[3]), 2) << (*it)[1] << ": no frame decoded";
    const double seconds = std::stod((*it)[2]);
    EXPECT_GT(seconds, 9.0) << (*it)[1];
    EXPECT_LT(seconds, 11.0) << (*it)[1];
  }
  EXPECT_EQ(images, 8) << result;
  EXPECT_EQ(videos, 4) << result;
}

}  // namespace
}  // namespace toptrace::figures
