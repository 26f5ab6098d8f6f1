// figures.toml read as every input is: a folder, FIFO or device at its name refused in the words
// of util/input_file.hpp (what `check` says too), and its `order` list checked in linear time.
#include "scene/figure_set_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::scene {
namespace {

namespace fs = std::filesystem;

std::string figure_set_refusal(const fs::path& dir) {
  try {
    load_figure_set_file(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(read)";
}

TEST(FigureSetFile, AFolderFifoDeviceOrDanglingLinkAtItsNameIsRefusedNotIgnored) {
  const toptrace::testing::TempDir dir("figure-set-file");
  EXPECT_TRUE(load_figure_set_file(dir.path()).path.empty());  // none: the folder's own page
  const fs::path file = dir.path() / "figures.toml";
  const std::string head = file.string() + ": cannot read the figure set file";
  fs::create_directories(file);
  EXPECT_EQ(figure_set_refusal(dir.path()), head + " (not a regular file: a folder)");
  fs::remove(file);
  ASSERT_EQ(::mkfifo(file.c_str(), 0600), 0);  // no writer: a blocking open would never return
  EXPECT_EQ(figure_set_refusal(dir.path()), head + " (not a regular file: a FIFO)");
  fs::remove(file);
  fs::create_symlink("/dev/zero", file);  // read without a limit before
  EXPECT_EQ(figure_set_refusal(dir.path()), head + " (not a regular file: a character device)");
  fs::remove(file);
  fs::create_symlink("nowhere.toml", file);
  EXPECT_EQ(figure_set_refusal(dir.path()), head + " (No such file or directory)");
  fs::remove(file);
  dir.write("figures.toml", "title = \"T\"\n");
  EXPECT_EQ(load_figure_set_file(dir.path()).title, "T");
  EXPECT_EQ(read_figure_set_file(file).title, "T");
}

// 1 000 000 names: the duplicate check was quadratic (about 10 minutes); a hash set makes it
// linear, a few seconds at most with toml++'s parse. The duplicate is found with its position.
TEST(FigureSetFile, AMillionNamesInOrderAreCheckedInLinearTime) {
  constexpr std::size_t kNames = 1000000;
  std::string text = "order = [";
  for (std::size_t i = 0; i < kNames; ++i) text += "\"f" + std::to_string(i) + "\",";
  const FigureSetFile f = parse_figure_set_file(text + "]\n", "figures.toml");
  ASSERT_EQ(f.order.size(), kNames);
  EXPECT_EQ(f.order.back().name, "f999999");
  try {
    parse_figure_set_file(text + "\"f0\"]\n", "figures.toml");
    ADD_FAILURE() << "a name given twice was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("figures.toml:1:" + std::to_string(text.size() + 1) +
                        ": order[1000000]: found \"f0\" a second time, expected each figure once"),
              std::string::npos)
        << what.substr(0, 300);
  }
}

}  // namespace
}  // namespace toptrace::scene
