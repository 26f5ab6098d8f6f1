// Start-up: the `toptrace` executable loads GL, Cairo, PLplot and libav only for the commands that
// draw and for --version, which names their versions (through toptrace-draw.so,
// app/draw_module.hpp). Which libraries a run loads is read from
// the dynamic loader itself (LD_DEBUG=libs); a missing or broken module or library is an error
// that names it and the package to install. Start-up times are in bench/run, not here.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "app/draw_module.hpp"
#include "app/exit_codes.hpp"
#include "subprocess.hpp"
#include "toptrace/version.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
using toptrace::testing::shell_quoted;

const fs::path kBin = TOPTRACE_BIN;
const fs::path kModule = kBin.parent_path() / kDrawModuleFile;
const std::string kSleepingScene = std::string(TOPTRACE_SOURCE_DIR) + "/scenes/sleeping.toml";

// The libraries only drawing needs: none of them may be loaded by the light commands.
const std::vector<std::string> kDrawingLibraries = {
    "libOSMesa.so", "libLLVM-",      "libEGL.so",     "libGL.so",
    "libcairo.so",  "libplplot.so",  "libavcodec.so", "libavformat.so",
    "libavutil.so", "libswscale.so", "libx264.so",    "libcrypto.so"};

// Runs a shell command line, stdout and stderr captured.
RunResult run_shell(const std::string& command_line) {
  const TempDir dir("startup-run");
  const fs::path out = dir / "stdout", err = dir / "stderr";
  const std::string command =
      command_line + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(command.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

// The file names of the shared libraries the dynamic loader initialised while `toptrace args`
// ran (its "calling init: PATH" lines), and the run.
struct LoadedRun {
  RunResult run;
  std::set<std::string> libraries;
};
LoadedRun loaded_by(const std::string& args) {
  const TempDir dir("startup-ld");
  const fs::path log = dir / "ld";
  LoadedRun r;
  r.run = run_shell("LD_DEBUG=libs LD_DEBUG_OUTPUT=" + shell_quoted(log) + " " +
                    shell_quoted(kBin) + " " + args);
  const std::regex init(R"(calling init: (\S+))");
  for (const auto& e : fs::directory_iterator(dir.path())) {  // ld.PID, one per process
    const std::string text = read_file(e.path());
    for (auto m = std::sregex_iterator(text.begin(), text.end(), init); m != std::sregex_iterator();
         ++m)
      r.libraries.insert(fs::path((*m)[1].str()).filename().string());
  }
  return r;
}

bool has_library(const std::set<std::string>& loaded, const std::string& prefix) {
  for (const std::string& name : loaded)
    if (name.starts_with(prefix)) return true;
  return false;
}

// A folder with bin/toptrace, copied, and bin/toptrace-draw.so as the test wants it.
struct Install {
  TempDir dir{"startup-install"};
  fs::path bin = dir / "bin";
  fs::path exe = bin / "toptrace";
  Install() {
    fs::create_directories(bin);
    fs::copy_file(kBin, exe);
  }
};

TEST(Startup, LightCommandsLoadNoDrawingLibrary) {
  const TempDir dir("startup-light");
  for (const std::string& args :
       {std::string("--help"), "check " + kSleepingScene,
        "simulate " + kSleepingScene + " --duration 0.2", std::string("table1"),
        "table1 --format json -o " + shell_quoted(dir / "t.json")}) {
    const LoadedRun r = loaded_by(args);
    EXPECT_EQ(r.run.exit_code, 0) << args << "\n" << r.run.err;
    // The log was read: the C++ runtime is always there.
    EXPECT_TRUE(has_library(r.libraries, "libstdc++.so")) << args;
    for (const std::string& heavy : kDrawingLibraries)
      EXPECT_FALSE(has_library(r.libraries, heavy)) << args << " loaded " << heavy;
  }
}

TEST(Startup, HelpOfEveryCommandNeedsNoModule) {
  for (const char* args : {"--help", "render --help", "figures --help", "sweep --help",
                           "merge --help", "hash --help"}) {
    const LoadedRun r = loaded_by(args);
    EXPECT_EQ(r.run.exit_code, 0) << args;
    EXPECT_TRUE(has_library(r.libraries, "libstdc++.so")) << args;
    EXPECT_FALSE(has_library(r.libraries, "toptrace-draw.so")) << args;
    EXPECT_FALSE(has_library(r.libraries, "libOSMesa.so")) << args;
  }
  const RunResult help = run_toptrace("--help");
  for (const char* command :
       {"check", "simulate", "table1", "render", "figures", "sweep", "merge", "hash"})
    EXPECT_NE(help.out.find(std::string("  ") + command + " "), std::string::npos)
        << command << "\n"
        << help.out;
  EXPECT_NE(help.out.find("Render a scene: stills (PNG) and animations"), std::string::npos);
  const RunResult render = run_toptrace("render --help");
  for (const char* flag :
       {"--png", "--mp4", "--frames", "--backend", "--msaa", "--segment", "Examples:"})
    EXPECT_NE(render.out.find(flag), std::string::npos) << flag << "\n" << render.out;
}

TEST(Startup, DrawingCommandsLoadTheModuleAndItsLibraries) {
  const TempDir dir("startup-render");
  const LoadedRun r = loaded_by("render " + kSleepingScene + " --png " +
                                shell_quoted(dir / "s.png") + " --size 160x120 --at 0.1");
  ASSERT_EQ(r.run.exit_code, 0) << r.run.err;
  EXPECT_GT(fs::file_size(dir / "s.png"), 100u);
  for (const char* lib : {"toptrace-draw.so", "libOSMesa.so", "libLLVM-", "libEGL.so",
                          "libcairo.so", "libplplot.so", "libavcodec.so", "libcrypto.so"})
    EXPECT_TRUE(has_library(r.libraries, lib)) << lib;
  // An argument the module refuses keeps its exit code and message.
  const RunResult bad = run_toptrace("render " + kSleepingScene + " --png x.png --fps 300");
  EXPECT_EQ(bad.exit_code, kExitBadInput);
  EXPECT_NE(bad.err.find("toptrace: error: --fps: found 300, expected 0 < fps <= 240"),
            std::string::npos)
      << bad.err;
}

// --version names the libraries the drawing commands run with, so it loads the module (and Mesa,
// libav, PLplot with it) as they do; without a module it still prints toptrace's own lines.
TEST(Startup, VersionLoadsTheModuleForTheLibrariesVersions) {
  const LoadedRun r = loaded_by("--version");
  EXPECT_EQ(r.run.exit_code, 0) << r.run.err;
  for (const char* lib :
       {"toptrace-draw.so", "libOSMesa.so", "libavcodec.so", "libx264.so", "libplplot.so"})
    EXPECT_TRUE(has_library(r.libraries, lib)) << lib;
  for (const char* line :
       {"\ncommit ", "\ndrawing module ", "\nMesa ", "\nlibavcodec ", "\nx264 core ", "\nPLplot "})
    EXPECT_NE(r.run.out.find(line), std::string::npos) << line << "\n" << r.run.out;

  const Install install;  // the executable alone
  const RunResult alone = run_shell(shell_quoted(install.exe) + " --version");
  EXPECT_EQ(alone.exit_code, 0) << alone.err;
  EXPECT_EQ(alone.out.rfind(std::string("toptrace ") + kVersion + "\ncommit ", 0), 0u) << alone.out;
  EXPECT_NE(alone.out.find("\nlibraries: unknown: --version: needs the drawing module "
                           "toptrace-draw.so"),
            std::string::npos)
      << alone.out;
}

TEST(Startup, WithoutTheModuleDrawingFailsClearlyAndTheRestWorks) {
  const Install install;
  const RunResult render = run_shell(shell_quoted(install.exe) + " render " + kSleepingScene +
                                     " --png " + shell_quoted(install.dir / "x.png"));
  EXPECT_EQ(render.exit_code, kExitFailure);
  EXPECT_EQ(render.err,
            "toptrace: error: render: needs the drawing module toptrace-draw.so (OpenGL, Cairo, "
            "PLplot, libav), which is neither beside this toptrace (" +
                (install.bin / "toptrace-draw.so").string() + ") nor installed (" +
                draw_module_paths(install.exe).at(1).string() +
                "); build it with `cmake --build build --target toptrace_draw_module`, or "
                "reinstall toptrace\n");
  EXPECT_FALSE(fs::exists(install.dir / "x.png"));
  const RunResult hash =
      run_shell(shell_quoted(install.exe) + " hash " + shell_quoted(kSleepingScene));
  EXPECT_EQ(hash.exit_code, kExitFailure);
  EXPECT_NE(hash.err.find("toptrace: error: hash: needs the drawing module"), std::string::npos)
      << hash.err;
  // Bad arguments are still refused before the module is looked for.
  EXPECT_EQ(
      run_shell(shell_quoted(install.exe) + " render " + kSleepingScene + " --msaa x").exit_code,
      kExitBadInput);

  const RunResult check = run_shell(shell_quoted(install.exe) + " check " + kSleepingScene);
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_EQ(check.out.rfind("ok: " + kSleepingScene, 0), 0u) << check.out;
  const RunResult table = run_shell(shell_quoted(install.exe) + " table1 --format csv");
  EXPECT_EQ(table.exit_code, 0) << table.err;
  EXPECT_GT(table.out.size(), 200u);
}

TEST(Startup, ABrokenModuleIsNamed) {
  const Install install;
  std::ofstream(install.bin / "toptrace-draw.so")
      << "This is not a shared object, only a text file that is longer than an ELF header.\n";
  const RunResult r =
      run_shell(shell_quoted(install.exe) + " render " + kSleepingScene + " --png x.png");
  EXPECT_EQ(r.exit_code, kExitFailure);
  const std::string module = (install.bin / "toptrace-draw.so").string();
  EXPECT_EQ(r.err, "toptrace: error: render: cannot load the drawing module " + module +
                       " (OpenGL, Cairo, PLplot, libav): " + module +
                       ": invalid ELF header; rebuild it (cmake --build build --target "
                       "toptrace_draw_module) or reinstall toptrace\n");
  // A shared object that is not toptrace's module (libstdc++, which every program loads).
  fs::copy_file(fs::canonical("/usr/lib/x86_64-linux-gnu/libstdc++.so.6"),
                install.bin / "toptrace-draw.so", fs::copy_options::overwrite_existing);
  const RunResult other =
      run_shell(shell_quoted(install.exe) + " render " + kSleepingScene + " --png x.png");
  EXPECT_EQ(other.exit_code, kExitFailure);
  EXPECT_NE(other.err.find("toptrace: error: render: the drawing module " + module +
                           " has no entry point toptrace_draw_main: "),
            std::string::npos)
      << other.err;
  EXPECT_NE(other.err.find("rebuild or reinstall toptrace\n"), std::string::npos) << other.err;

  // A library that is not one, which the module needs through LLVM, not in the table of
  // missing_library_advice(): named, with the generic advice.
  const fs::path fake = install.dir / "fake";
  fs::create_directories(fake);
  std::ofstream(fake / "libffi.so.8").flush();
  fs::copy_file(kModule, install.bin / "toptrace-draw.so", fs::copy_options::overwrite_existing);
  const RunResult lib =
      run_shell("LD_LIBRARY_PATH=" + shell_quoted(fake) + " " + shell_quoted(install.exe) +
                " render " + kSleepingScene + " --png x.png");
  EXPECT_EQ(lib.exit_code, kExitFailure);
  EXPECT_NE(lib.err.find("libffi.so.8: file too short; scripts/install-deps.sh installs every "
                         "library toptrace needs\n"),
            std::string::npos)
      << lib.err;
}

TEST(Startup, ABrokenLibraryIsNamedWithItsPackage) {
  // A libavcodec that is not one, found first: the loader refuses it as it would a missing one.
  const Install install;
  fs::copy_file(kModule, install.bin / "toptrace-draw.so");
  const fs::path fake = install.dir / "fake";
  fs::create_directories(fake);
  std::ofstream(fake / "libavcodec.so.59").flush();  // empty
  const std::string env = "LD_LIBRARY_PATH=" + shell_quoted(fake) + " ";
  const RunResult r = run_shell(env + shell_quoted(install.exe) + " render " + kSleepingScene +
                                " --mp4 " + shell_quoted(install.dir / "x.mp4"));
  EXPECT_EQ(r.exit_code, kExitFailure);
  EXPECT_NE(r.err.find("toptrace: error: render: cannot load the drawing module"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("libavcodec.so.59 is libav's codecs, for the H.264 video; install the "
                       "Debian package libavcodec59 (apt-get install libavcodec59)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(install.dir / "x.mp4"));
  // The light commands do not need it.
  EXPECT_EQ(run_shell(env + shell_quoted(install.exe) + " check " + kSleepingScene).exit_code, 0);
}

TEST(Startup, TheInstalledModuleIsFoundBesideTheInstalledExecutable) {
  const TempDir prefix("startup-prefix");
  const RunResult installed =
      run_shell(std::string("'") + CMAKE_COMMAND + "' --install '" + TOPTRACE_BINARY_DIR +
                "' --prefix " + shell_quoted(prefix.path()));
  ASSERT_EQ(installed.exit_code, 0) << installed.out << installed.err;
  const fs::path exe = prefix / "bin/toptrace";
  ASSERT_TRUE(fs::exists(exe));
  const std::vector<fs::path> paths = draw_module_paths(exe);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_FALSE(fs::exists(paths[0]));
  EXPECT_TRUE(fs::exists(paths[1])) << paths[1];
  const RunResult r = run_shell(shell_quoted(exe) + " render " + kSleepingScene + " --png " +
                                shell_quoted(prefix / "s.png") + " --size 160x120 -q");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(prefix / "s.png"), 100u);
}

TEST(Startup, ModulePathsAreBesideTheExecutableThenInTheInstallTree) {
  const std::vector<fs::path> paths = draw_module_paths("/opt/tt/bin/toptrace");
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0], "/opt/tt/bin/toptrace-draw.so");
  EXPECT_EQ(paths[1].filename(), "toptrace-draw.so");
  EXPECT_EQ(paths[1].string().rfind("/opt/tt/", 0), 0u) << paths[1];
  EXPECT_EQ(paths[1].string().find(".."), std::string::npos) << paths[1];
}

TEST(Startup, LoaderMessagesGiveTheDebianPackage) {
  EXPECT_EQ(missing_library_advice(
                "libOSMesa.so.8: cannot open shared object file: No such file or directory"),
            "libOSMesa.so.8 is the OSMesa OpenGL backend (--backend osmesa, the default); install "
            "the Debian package libosmesa6 (apt-get install libosmesa6)");
  EXPECT_EQ(missing_library_advice("/usr/lib/x86_64-linux-gnu/libLLVM-15.so.1: file too short"),
            "libLLVM-15.so.1 is LLVM, with which the OSMesa backend compiles its shaders; install "
            "the Debian package libllvm15 (apt-get install libllvm15)");
  EXPECT_NE(missing_library_advice("libEGL.so.1: cannot open shared object file").find("libegl1"),
            std::string::npos);
  EXPECT_NE(
      missing_library_advice("libplplot.so.17: cannot open shared object file").find("libplplot17"),
      std::string::npos);
  EXPECT_EQ(missing_library_advice("libfoo.so.1: cannot open shared object file"), "");
  EXPECT_EQ(missing_library_advice("no colon here"), "");
}

}  // namespace
}  // namespace toptrace::app
