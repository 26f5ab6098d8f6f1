// Util's enforcement points for what is read back and written (issue 20): the one rule for
// paths inside a folder, the typed JSON reader, a folder's record of its files, the test that an
// output is not an input, and the writer's folders made only once a file is whole.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "temp_dir.hpp"
#include "util/atomic_file.hpp"
#include "util/confined_dir.hpp"
#include "util/error.hpp"
#include "util/file_record.hpp"
#include "util/html.hpp"
#include "util/json_input.hpp"
#include "util/relative_path.hpp"
#include "util/same_file.hpp"

namespace toptrace {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(not refused)";
}

TEST(RelativePath, OneRuleForEveryPathInsideAFolder) {
  EXPECT_FALSE(relative_path_problem("a.png"));
  EXPECT_FALSE(relative_path_problem("sub/dir/a.png"));
  EXPECT_FALSE(relative_path_problem("./a.png"));
  EXPECT_NE(relative_path_problem("")->find("empty path"), std::string::npos);
  EXPECT_NE(relative_path_problem("/etc/passwd")->find("no leading '/'"), std::string::npos);
  EXPECT_NE(relative_path_problem("../x")->find("no '..' component"), std::string::npos);
  EXPECT_NE(relative_path_problem("a/../../x")->find("no '..'"), std::string::npos);
  EXPECT_NE(relative_path_problem("a\nb")->find("control characters"), std::string::npos);
  EXPECT_NE(relative_path_problem(std::string("a\0b", 3))->find("control"), std::string::npos);
  EXPECT_NE(relative_path_problem(std::string(256, 'a'))->find("at most 255 bytes"),
            std::string::npos);
  EXPECT_FALSE(relative_path_problem(std::string(255, 'a')));
  EXPECT_NE(relative_path_problem(std::string(250, 'a'), 20)->find("at most 235 bytes"),
            std::string::npos);
  const std::string deep = std::string(100, 'a') + "/" + std::string(1899, 'a');
  EXPECT_NE(relative_path_problem(deep)->find("at most 1024 bytes"), std::string::npos);
}

TEST(JsonInput, RefusesWrongTypesRangesLengthsAndPathsNamingFileAndKey) {
  const JsonInput in(R"({"n": 7, "big": 18446744073709551615, "x": 1.5, "s": "abc",
                         "p": "../up", "h": "00ff", "o": {"k": [1, 2, 3]}, "z": null})",
                     "f.json");
  const auto& r = in.root();
  EXPECT_EQ(in.integer(r, "n", "", 0, 10), 7);
  EXPECT_EQ(refusal([&] { in.integer(r, "n", "", 0, 5); }),
            "f.json: key 'n': found 7, expected 0 ... 5");
  EXPECT_EQ(refusal([&] { in.integer(r, "big", "", 0, 5); }),
            "f.json: key 'big': found 18446744073709551615, expected 0 ... 5");
  EXPECT_EQ(refusal([&] { in.integer(r, "x", "", 0, 5); }), "f.json: key 'x' must be an integer");
  EXPECT_EQ(refusal([&] { in.text(r, "s", "", 2); }),
            "f.json: key 's' is a string of 3 bytes, expected at most 2");
  EXPECT_EQ(refusal([&] { in.relative_path(r, "p", ""); }),
            "f.json: key 'p': found \"../up\", expected a path inside the folder (no '..' "
            "component)");
  EXPECT_EQ(in.hex(r, "h", "", 4), "00ff");
  EXPECT_EQ(refusal([&] { in.hex(r, "p", "", 5); }),
            "f.json: key 'p' must be 5 lowercase hex digits");
  EXPECT_EQ(refusal([&] { in.array(in.object(r, "o", ""), "k", "o", 2); }),
            "f.json: o: key 'k' holds 3 elements, expected at most 2");
  EXPECT_EQ(refusal([&] { in.member(r, "missing", ""); }), "f.json: missing key 'missing'");
  EXPECT_TRUE(std::isnan(in.number_or_null(r, "z", "")));
  EXPECT_EQ(refusal([] { JsonInput("[1]", "a.json"); }), "a.json: expected a JSON object");
  EXPECT_EQ(refusal([] { JsonInput("{", "a.json"); }).rfind("a.json: not valid JSON: ", 0), 0u);
}

TEST(JsonInput, AFileLargerThanItsLimitIsRefusedBeforeItIsParsed) {
  const TempDir dir;
  const fs::path f = dir.write("big.json", "{\"a\": \"" + std::string(5000, 'x') + "\"}");
  EXPECT_EQ(refusal([&] { JsonInput::read(f, 1000, "result"); }),
            f.string() + ": cannot read the result: it holds 5009 bytes, expected at most 1000");
  EXPECT_EQ(JsonInput::read(f, 10000, "result").root().size(), 1u);
  EXPECT_EQ(refusal([&] { JsonInput::read(dir / "none.json", 1000, "result"); }),
            (dir / "none.json").string() + ": cannot read the result (No such file or directory)");
}

TEST(FileRecord, RemovesOnlyTheFilesItRecordsAndNeverThroughALink) {
  const TempDir dir;
  const fs::path folder = dir / "report";
  fs::create_directories(folder);
  std::ofstream(folder / "mine.png") << "a";
  std::ofstream(folder / "users.png") << "b";
  std::ofstream(dir / "target.png") << "c";
  fs::create_symlink(dir / "target.png", folder / "link.png");
  {
    FileRecord record(folder, folder);
    record.add("mine.png");
    record.add("link.png");
    record.save();
  }
  FileRecord again(folder, folder);
  EXPECT_TRUE(again.holds("mine.png"));
  EXPECT_FALSE(again.holds("users.png"));
  EXPECT_TRUE(again.remove("mine.png"));
  EXPECT_FALSE(again.remove("users.png"));  // not recorded: not ours
  EXPECT_FALSE(again.remove("link.png"));   // a link is never removed through
  EXPECT_TRUE(fs::exists(folder / "users.png"));
  EXPECT_EQ(testing::read_file(dir / "target.png"), "c");
  EXPECT_NE(refusal([&] { again.add("sub/x.png"); }).find("no '/'"), std::string::npos);
  // A record that is not one is refused by key.
  std::ofstream(folder / FileRecord::kFileName) << R"({"files": ["ok.png", "../escape"]})";
  EXPECT_EQ(refusal([&] { FileRecord(folder, folder); }),
            (folder / FileRecord::kFileName).string() +
                ": files[1]: found \"../escape\", expected a file name in the folder (no '/')");
}

// A record under a name of its own (a figure set's) and the default one in the same folder are
// two records: neither holds, nor lets remove, what the other lists.
TEST(FileRecord, ARecordUnderANameOfItsOwnIsSeparateFromTheFolderDefault) {
  const TempDir dir;
  const fs::path folder = dir / "out";
  fs::create_directories(folder);
  std::ofstream(folder / "frame.png") << "a";
  std::ofstream(folder / "index.html") << "b";
  {
    FileRecord frames(folder, folder);
    frames.add("frame.png");
    frames.save();
    FileRecord set(folder, folder, ".toptrace-figures");
    set.add("index.html");
    set.save();
  }
  EXPECT_TRUE(fs::is_regular_file(folder / ".toptrace-figures"));
  FileRecord frames(folder, folder), set(folder, folder, ".toptrace-figures");
  EXPECT_EQ(set.file_name(), ".toptrace-figures");
  EXPECT_TRUE(frames.holds("frame.png"));
  EXPECT_FALSE(frames.holds("index.html"));
  EXPECT_FALSE(set.holds("frame.png"));
  EXPECT_FALSE(set.remove("frame.png"));
  EXPECT_FALSE(frames.remove("index.html"));
  EXPECT_TRUE(fs::exists(folder / "frame.png"));
  EXPECT_TRUE(set.remove("index.html"));
  EXPECT_FALSE(fs::exists(folder / "index.html"));
}

TEST(SameFile, AnOutputThatIsAnInputIsRefusedHoweverItIsSpelled) {
  const TempDir dir;
  const fs::path a = dir.write("a.mp4", "x");
  fs::create_directories(dir / "sub");
  fs::create_symlink(a, dir / "sub" / "link.mp4");
  EXPECT_TRUE(same_file(a, dir / "sub" / ".." / "a.mp4"));
  EXPECT_TRUE(same_file(a, dir / "sub" / "link.mp4"));
  EXPECT_FALSE(same_file(a, dir / "b.mp4"));
  EXPECT_EQ(refusal([&] {
              refuse_output_among_inputs(dir / "sub/link.mp4", {dir / "b", a}, "merge");
            }),
            "merge: " + (dir / "sub/link.mp4").string() + " is also an input (" + a.string() +
                "); choose another output");
  EXPECT_TRUE(same_or_inside(dir / "sub", dir.path()));
  EXPECT_TRUE(same_or_inside(dir.path(), dir.path()));
  EXPECT_FALSE(same_or_inside(dir.path(), dir / "sub"));
}

TEST(AtomicFile, FoldersInsideTheRootAreMadeOnlyWhenTheFileIsWhole) {
  const TempDir dir;
  const fs::path out = dir / "out";
  {
    AtomicFile file(out / "a" / "b" / "x.txt", out);
    EXPECT_TRUE(fs::is_directory(out));  // the root: the user named it
    EXPECT_FALSE(fs::exists(out / "a")) << "a folder made before the file was whole";
    file.write("half");
  }  // never committed
  EXPECT_FALSE(fs::exists(out / "a"));
  EXPECT_TRUE(fs::is_empty(out)) << "the temporary file is gone";
  AtomicFile file(out / "a" / "b" / "x.txt", out);
  file.write("whole");
  file.commit();
  EXPECT_EQ(testing::read_file(out / "a" / "b" / "x.txt"), "whole");
  EXPECT_FALSE(file.replaced());
  // A link made at a missing folder between the start and the commit is refused then.
  fs::create_directories(dir / "elsewhere");
  AtomicFile late(out / "c" / "y.txt", out);
  late.write("late");
  fs::create_directory_symlink(dir / "elsewhere", out / "c");
  EXPECT_NE(refusal([&] { late.commit(); }).find("refusing to write through the symbolic link"),
            std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir / "elsewhere"));
}

TEST(AtomicFile, AFolderAtTheFinalPathAndANameTooLongAreRefusedBeforeWriting) {
  const TempDir dir;
  fs::create_directories(dir / "out" / "x.png");
  EXPECT_EQ(refusal([&] { AtomicFile(dir / "out" / "x.png", dir / "out"); }),
            "cannot write " + (dir / "out" / "x.png").string() + ": it is a folder");
  EXPECT_EQ(refusal([&] { AtomicFile(dir / "out" / "x.png"); }),
            "cannot write " + (dir / "out" / "x.png").string() + ": it is a folder");
  const std::string longest(255, 'n');  // the temporary name is shortened, so this one fits
  AtomicFile file(dir / "out" / longest, dir / "out");
  file.write("ok");
  file.commit();
  EXPECT_TRUE(fs::exists(dir / "out" / longest));
}

TEST(AtomicFile, AFailedWriteNamesTheFileAndTheReason) {
  const TempDir dir;
  // /dev/full refuses every write with ENOSPC: a stream to it through the same buffer.
  const fs::path path = dir / "x.csv";
  AtomicFile file(path);
  const int full = ::open("/dev/full", O_WRONLY);
  ASSERT_GE(full, 0);
  ::dup2(full, std::stoi(file.temp_path().filename().string()));
  ::close(full);
  try {
    file.write("x");
    FAIL() << "written to /dev/full";
  } catch (const RuntimeError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + path.string() + ": No space left on device");
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(Html, OneEscapeForTextAndAttributesInEitherQuote) {
  EXPECT_EQ(html_escape("a<b>&\"c' d"), "a&lt;b&gt;&amp;&quot;c&#39; d");
}

}  // namespace
}  // namespace toptrace
