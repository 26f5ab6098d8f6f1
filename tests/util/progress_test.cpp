// Progress: the text of each mode, and when it prints, with an explicit clock.
#include "util/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

namespace toptrace {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

// A FILE* whose contents the test can read back.
class Capture {
 public:
  Capture() : file_(std::tmpfile(), &std::fclose) {}
  std::FILE* get() { return file_.get(); }
  std::string text() {
    std::fflush(file_.get());
    std::rewind(file_.get());
    std::string out;
    for (int c; (c = std::fgetc(file_.get())) != EOF;) out += static_cast<char>(c);
    return out;
  }

 private:
  std::unique_ptr<std::FILE, decltype(&std::fclose)> file_;
};

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

TEST(Progress, LineShowsPercentFramesRateAndEta) {
  // 300 of 600 frames in 5 s: 60 fps, 300 left -> 5 s.
  EXPECT_EQ(Progress::format_line("render", 300, 600, 5.0),
            "render   50%  300/600  60.0 fps  ETA 0:05");
  EXPECT_EQ(Progress::format_line("render", 1, 7200, 1.0),
            "render    0%  1/7200  1.0 fps  ETA 1:59:59");
  EXPECT_EQ(Progress::format_line("render", 0, 10, 0.0), "render    0%  0/10  0.0 fps  ETA --:--");
  EXPECT_EQ(Progress::format_bar("render", 300, 600, 5.0, 10),
            "render [#####-----]   50%  300/600  60.0 fps  ETA 0:05");
}

TEST(Progress, PlainLinesEveryTenPercentWhenNotATerminal) {
  Capture out;
  Progress progress(100, "render", Progress::Mode::Lines, out.get());
  const auto t0 = Progress::Clock::now();
  for (int done = 1; done <= 100; ++done) progress.update(done, t0 + milliseconds(10 * done));
  progress.finish(t0 + milliseconds(1000));
  const std::string text = out.text();
  EXPECT_EQ(count(text, "\n"), 10) << text;  // 10 %, 20 %, ..., 90 %, then the final line
  EXPECT_EQ(count(text, "\r"), 0);
  EXPECT_NE(text.find("render   10%  10/100"), std::string::npos) << text;
  EXPECT_NE(text.find("render   90%  90/100"), std::string::npos) << text;
  EXPECT_NE(text.find("render done  100/100 in 1.0 s, 100.0 fps\n"), std::string::npos) << text;
}

TEST(Progress, PlainLinesAlsoEveryFiveSecondsWhenSlow) {
  Capture out;
  Progress progress(1000, "render", Progress::Mode::Lines, out.get());
  const auto t0 = Progress::Clock::now();
  progress.update(1, t0 + seconds(1));   // < 10 %, < 5 s: nothing
  progress.update(2, t0 + seconds(6));   // 5 s since the start: a line
  progress.update(3, t0 + seconds(7));   // nothing
  progress.update(4, t0 + seconds(12));  // a line
  EXPECT_EQ(count(out.text(), "\n"), 2) << out.text();
}

TEST(Progress, TerminalRedrawsInPlace) {
  Capture out;
  Progress progress(50, "render", Progress::Mode::Terminal, out.get());
  const auto t0 = Progress::Clock::now();
  for (int done = 1; done <= 20; ++done) progress.update(done, t0 + milliseconds(200 * done));
  progress.finish(t0 + seconds(4));
  const std::string text = out.text();
  EXPECT_EQ(count(text, "\r"), 21);  // 20 redraws (>= 100 ms apart) and the final line
  EXPECT_EQ(count(text, "\n"), 1);   // only the final line ends
  EXPECT_NE(text.find("\033[K"), std::string::npos);
  EXPECT_NE(text.find("render [############------------------]   40%  20/50"), std::string::npos)
      << text;
  EXPECT_NE(text.find("render stopped  20/50 in 4.0 s, 5.0 fps"), std::string::npos) << text;
}

TEST(Progress, TerminalRedrawIsRateLimited) {
  Capture out;
  Progress progress(1000, "render", Progress::Mode::Terminal, out.get());
  const auto t0 = Progress::Clock::now();
  for (int done = 1; done <= 100; ++done)
    progress.update(done, t0 + milliseconds(done));  // 1 ms apart
  EXPECT_EQ(count(out.text(), "\r"), 1);             // at 100 ms only
}

TEST(Progress, QuietPrintsNothing) {
  Capture out;
  Progress progress(10, "render", Progress::Mode::Quiet, out.get());
  for (int done = 1; done <= 10; ++done) progress.update(done);
  progress.finish();
  EXPECT_EQ(out.text(), "");
}

TEST(Progress, AutoPicksLinesForAFile) {
  Capture out;
  EXPECT_EQ(Progress(10, "x", Progress::Mode::Auto, out.get()).mode(), Progress::Mode::Lines);
}

}  // namespace
}  // namespace toptrace
