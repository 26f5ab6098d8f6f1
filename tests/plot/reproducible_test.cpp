// The same figure gives the same bytes: twice in a row, and from several threads at once.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "plot/output.hpp"
#include "plot_test_util.hpp"
#include "sample_figures.hpp"

namespace toptrace::plot {
namespace {

TEST(Reproducible, TwoRendersGiveIdenticalBytesInEveryFormat) {
  const Figure f = samples::frequency();
  for (Format format : {Format::Png, Format::Pdf, Format::Svg}) {
    const std::string a = render_bytes(f, format), b = render_bytes(f, format);
    EXPECT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << "format " << static_cast<int>(format);
  }
  EXPECT_EQ(render_rgba(f, 400, 170).rgba, render_rgba(f, 400, 170).rgba);
}

TEST(Reproducible, ThreadsPlottingAtOnceNeitherCrashNorChangeTheBytes) {
  const Figure figures[] = {samples::effective_potential(), samples::frequency()};
  std::vector<std::string> reference;
  for (const Figure& f : figures)
    for (Format format : {Format::Png, Format::Pdf, Format::Svg})
      reference.push_back(render_bytes(f, format, {.dpi = 100}));
  const auto inset = render_rgba(samples::strip_chart(), 420, 200).rgba;

  constexpr int kThreads = 4;
  std::vector<std::vector<std::string>> results(kThreads);
  std::vector<char> inset_same(kThreads, 0);  // not vector<bool>: one byte per thread
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      // Each thread its own order, so that different figures interleave.
      for (int k = 0; k < 2; ++k) {
        const Figure& f = figures[(t + k) % 2];
        for (Format format : {Format::Png, Format::Pdf, Format::Svg})
          results[t].push_back(render_bytes(f, format, {.dpi = 100}));
      }
      inset_same[t] = render_rgba(samples::strip_chart(), 420, 200).rgba == inset;
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_EQ(results[t].size(), 6u);
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 3; ++i)
        EXPECT_TRUE(results[t][3 * k + i] == reference[3 * ((t + k) % 2) + i])
            << "thread " << t << " figure " << (t + k) % 2 << " format " << i;
    EXPECT_TRUE(inset_same[t]) << "thread " << t;
  }
}

}  // namespace
}  // namespace toptrace::plot

namespace toptrace::plot {
namespace {

std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Reproducible, TwoProcessesWriteIdenticalFiles) {
  testing::TempDir a, b;
  int status = -1;
  testing::run(std::string(TOPTRACE_PLOT_DEMO) + " " + a.path().string(), &status);
  ASSERT_EQ(status, 0);
  testing::run(std::string(TOPTRACE_PLOT_DEMO) + " " + b.path().string(), &status);
  ASSERT_EQ(status, 0);
  ASSERT_EQ(a.entries(), b.entries());
  ASSERT_GE(a.entries().size(), 10u);
  for (const std::string& name : a.entries())
    EXPECT_TRUE(file_bytes(a / name) == file_bytes(b / name)) << name;
}

}  // namespace
}  // namespace toptrace::plot
