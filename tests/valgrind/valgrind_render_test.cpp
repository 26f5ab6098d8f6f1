// A short render through the real `toptrace` under valgrind memcheck: one 160x120 still and a
// 3-frame MP4 from one scene (OSMesa, x264, Cairo labels, the HUD), in one process. Errors are
// read from memcheck's XML. An error is ours when the innermost frame that is not an allocator
// or a C/C++ runtime frame lies in the toptrace binary or our sources; any such error fails the
// test. Errors inside Mesa, LLVM, x264, fontconfig, cairo are suppressed by valgrind.supp (each
// entry says why), and any other third-party error is printed but does not fail.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "media/png.hpp"
#include "mp4_probe.hpp"

namespace toptrace::valgrind {
namespace {

namespace fs = std::filesystem;

struct Frame {
  std::string fn, obj, dir, file;
};
struct Error {
  std::string kind, what;
  std::vector<Frame> stack;
};

// XML text with its five entities decoded (C++ names are full of &lt; and &amp;).
std::string unescape(std::string text) {
  for (const auto& [entity, c] :
       {std::pair{"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}, {"&amp;", '&'}}) {
    const std::string e = entity;
    for (std::size_t at = text.find(e); at != std::string::npos; at = text.find(e, at + 1))
      text.replace(at, e.size(), 1, c);
  }
  return text;
}

// The text of the first <tag>...</tag> in `block` (no nesting of the same tag in memcheck XML).
std::string element(const std::string& block, const std::string& tag) {
  const std::size_t begin = block.find("<" + tag + ">");
  if (begin == std::string::npos) return "";
  const std::size_t start = begin + tag.size() + 2;
  const std::size_t end = block.find("</" + tag + ">", start);
  return end == std::string::npos ? "" : block.substr(start, end - start);
}

std::string text_of(const std::string& block, const std::string& tag) {
  return unescape(element(block, tag));
}

// Every <error> of a memcheck XML file, with its first <stack>.
std::vector<Error> parse_errors(const std::string& xml) {
  std::vector<Error> errors;
  for (std::size_t at = xml.find("<error>"); at != std::string::npos;
       at = xml.find("<error>", at + 1)) {
    const std::string block = xml.substr(at, xml.find("</error>", at) - at);
    Error e;
    e.kind = text_of(block, "kind");
    e.what = text_of(block, "what");
    if (e.what.empty()) e.what = text_of(element(block, "xwhat"), "text");
    const std::string stack = element(block, "stack");
    for (std::size_t f = stack.find("<frame>"); f != std::string::npos;
         f = stack.find("<frame>", f + 1)) {
      const std::string frame = stack.substr(f, stack.find("</frame>", f) - f);
      e.stack.push_back({text_of(frame, "fn"), text_of(frame, "obj"), text_of(frame, "dir"),
                         text_of(frame, "file")});
    }
    errors.push_back(e);
  }
  return errors;
}

// Allocators and runtime helpers stand between the cause and the error; skip them.
bool is_runtime(const Frame& f) {
  for (const char* lib : {"vgpreload", "/libc.so", "/libstdc++.so", "/libm.so", "/libgcc_s.so"})
    if (f.obj.find(lib) != std::string::npos) return true;
  return false;
}

// The executable, or the drawing module beside it (src/app/draw_module.hpp), where the render runs.
bool is_ours(const Frame& f) {
  const fs::path bin = TOPTRACE_BIN;
  return f.obj == bin.string() || f.obj == (bin.parent_path() / "toptrace-draw.so").string() ||
         (!f.dir.empty() && f.dir.rfind(TOPTRACE_SOURCE_DIR, 0) == 0);
}

// The error is ours when its innermost non-runtime frame is.
bool attributable_to_us(const Error& e) {
  for (const Frame& f : e.stack)
    if (!is_runtime(f)) return is_ours(f);
  return false;
}

std::string describe(const Error& e) {
  std::ostringstream out;
  out << e.kind << ": " << e.what << "\n";
  for (std::size_t i = 0; i < e.stack.size() && i < 12; ++i) {
    const Frame& f = e.stack[i];
    out << "    " << (f.fn.empty() ? "?" : f.fn) << "  (" << f.obj << ")\n";
  }
  return out.str();
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Valgrind, ShortStillAndMp4HaveNoMemcheckErrorInOurCode) {
  const fs::path dir =
      fs::temp_directory_path() / ("toptrace_valgrind_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scene = dir / "v.toml";
  std::ofstream(scene) << "title = \"valgrind\"\n"
                          "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
                          "[initial]\nmotion = \"awakened\"\npsi_dot = \"10 rev/s\"\n"
                          "theta_dot = \"0.2 rad/s\"\n"
                          "[simulation]\nduration = 1.0\n"
                          "[render]\nsize = \"160x120\"\n"
                          "[animation]\nfps = 10\nspeed = 1.0\nduration = 0.2\n"
                          "[[output]]\nkind = \"png\"\npath = \"still.png\"\nat = 0.5\n"
                          "[[output]]\nkind = \"mp4\"\npath = \"anim.mp4\"\n";
  ASSERT_EQ(std::system("valgrind --version >/dev/null 2>&1"), 0)
      << "valgrind is not installed (deps/debian-packages.txt lists it: apt-get install valgrind)";
  const fs::path xml = dir / "memcheck.xml", out = dir / "out";
  std::string command = "LD_PRELOAD='" TOPTRACE_HWY_SHIM "' valgrind --tool=memcheck --xml=yes";
  command += " --xml-file='" + xml.string() + "' --error-exitcode=99 --leak-check=full";
  command += " --show-leak-kinds=definite --errors-for-leak-kinds=definite --num-callers=40";
  command += " --suppressions='" TOPTRACE_SOURCE_DIR "/tests/valgrind/valgrind.supp'";
  command += " '" TOPTRACE_BIN "' render '" + scene.string() + "' -o '" + out.string() + "'";
  command += " --quiet >'" + (dir / "log").string() + "' 2>&1";
  const int status = std::system(command.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const std::string log = read_text(dir / "log");

  const std::string report = read_text(xml);
  ASSERT_NE(report.find("<status>\n  <state>FINISHED</state>"), std::string::npos)
      << "memcheck did not run to the end (exit " << code << "):\n"
      << log;
  const std::vector<Error> errors = parse_errors(report);
  std::string ours, theirs;
  int ours_count = 0;
  for (const Error& e : errors) {
    ours_count += attributable_to_us(e);
    (attributable_to_us(e) ? ours : theirs) += describe(e);
  }
  EXPECT_EQ(ours, "") << "memcheck errors in toptrace's code:\n" << ours;
  if (!theirs.empty()) std::cerr << "third-party errors not suppressed:\n" << theirs;
  // What valgrind.supp hid, for docs/robustness.md (ctest -V shows it).
  const std::string counts = element(report, "suppcounts");
  for (std::size_t at = counts.find("<pair>"); at != std::string::npos;
       at = counts.find("<pair>", at + 1)) {
    const std::string pair = counts.substr(at, counts.find("</pair>", at) - at);
    std::cerr << "suppressed " << text_of(pair, "count") << "x: " << text_of(pair, "name") << "\n";
  }
  std::cerr << "memcheck: " << errors.size() << " errors not suppressed, " << ours_count
            << " of them in our code\n";
  // 99 is memcheck's code for "errors found"; anything else is toptrace's own exit code.
  EXPECT_TRUE(code == 0 || (code == 99 && ours.empty())) << "exit " << code << ":\n" << log;

  // The render itself succeeded under memcheck.
  const Image still = media::read_png(out / "still.png");
  EXPECT_EQ(still.width, 160);
  EXPECT_EQ(still.height, 120);
  const media::testing::DecodedMp4 mp4 = media::testing::decode_mp4(out / "anim.mp4");
  EXPECT_EQ(mp4.stream_nb_frames, 3);  // round(0.2 s · 10 fps / 1) + 1
  EXPECT_EQ(mp4.width, 160);
  fs::remove_all(dir);
}

// The attribution rule on a hand-made report: an uninitialised read in Mesa called from our
// code is theirs; a leak whose allocation is made by our code through operator new is ours.
TEST(Valgrind, AttributionLooksPastAllocatorsToTheInnermostLibrary) {
  const std::string bin = fs::path(TOPTRACE_BIN).string();
  const std::string xml =
      "<error><kind>UninitCondition</kind><what>Conditional jump</what><stack>"
      "<frame><obj>/usr/lib/x86_64-linux-gnu/libOSMesa.so.8</obj></frame>"
      "<frame><fn>toptrace::render::Renderer::render</fn><obj>" +
      bin +
      "</obj></frame></stack></error>"
      "<error><kind>Leak_DefinitelyLost</kind><xwhat><text>16 bytes</text></xwhat><stack>"
      "<frame><fn>operator new(unsigned long)</fn>"
      "<obj>/usr/libexec/valgrind/vgpreload_memcheck-amd64-linux.so</obj></frame>"
      "<frame><fn>std::__cxx11::basic_string::_M_create</fn>"
      "<obj>/usr/lib/x86_64-linux-gnu/libstdc++.so.6.0.30</obj></frame>"
      "<frame><fn>toptrace::scene::parse_scene</fn><obj>" +
      bin +
      "</obj></frame></stack></error>"
      "<error><kind>InvalidRead</kind><what>Invalid read of size 4</what><stack>"
      "<frame><fn>toptrace::pipeline::run_plan</fn><obj>" +
      (fs::path(bin).parent_path() / "toptrace-draw.so").string() +
      "</obj></frame></stack></error>";
  const std::vector<Error> errors = parse_errors(xml);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_TRUE(attributable_to_us(errors[2]));  // in the drawing module
  EXPECT_EQ(errors[0].kind, "UninitCondition");
  EXPECT_FALSE(attributable_to_us(errors[0]));
  EXPECT_EQ(errors[1].what, "16 bytes");
  EXPECT_TRUE(attributable_to_us(errors[1]));
}

}  // namespace
}  // namespace toptrace::valgrind
