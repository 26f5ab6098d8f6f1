#include "app/cli.hpp"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

#include "app/exit_codes.hpp"
#include "app/version_text.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"

namespace toptrace::app {
namespace {

// The errors a path's own shape or the folders on it cause, not the disk.
bool is_bad_path(const std::error_code& code) {
  if (code.category() != std::generic_category() && code.category() != std::system_category())
    return false;
  switch (code.value()) {
    case ENAMETOOLONG:
    case ELOOP:
    case ENOTDIR:
    case ENOENT:
    case EACCES:
    case EPERM:
    case EEXIST:
    case EISDIR:
    case EROFS:
      return true;
    default:
      return false;
  }
}

// "PATH: reason" (and the second path, where there is one), not libstdc++'s "filesystem error:
// status: reason [PATH]".
std::string filesystem_error_text(const std::filesystem::filesystem_error& e) {
  std::string text = e.path1().empty() ? std::string("a path") : e.path1().string();
  if (!e.path2().empty()) text += " -> " + e.path2().string();
  return text + ": " + e.code().message();
}

}  // namespace

void configure_root(CLI::App& root) {
  root.description(
      "toptrace: the heavy top with a fixed point (the Lagrange top and any rigid body), "
      "simulated from scene files.");
  root.name("toptrace");  // in "Usage: toptrace ...", however it was started
  root.set_version_flag(
      "--version",
      [] {
        std::error_code ec;
        std::string text = version_text(std::filesystem::read_symlink("/proc/self/exe", ec));
        text.pop_back();  // CLI11 ends the line
        return text;
      },
      "Print the version, the git commit and the versions of Mesa, libavcodec, x264 and PLplot "
      "this toptrace runs with, and exit");
  root.require_subcommand(1);
  root.footer(
      "Examples:\n"
      "  toptrace check scenes/*.toml\n"
      "  toptrace simulate scenes/awakened_n10.toml --dt 0.01 -o awakened.csv\n"
      "  toptrace table1\n"
      "Exit codes: 0 success, 2 bad input (scene file or arguments), 1 anything else,\n"
      "130 stopped by SIGINT/SIGTERM (what was written is complete; a plain animation keeps its\n"
      "frames so far).\n"
      "Scene format: docs/scenes.md. Help on a command: toptrace COMMAND --help\n");
}

int run_cli(CLI::App& root, int argc, const char* const* argv) {
  try {
    // SIGINT/SIGTERM only raise a flag for the whole command: each one stops where its result
    // is still whole (Interrupted, exit 130) instead of dying with a temporary file left.
    const InterruptGuard guard;
    root.parse(argc, argv);
    return kExitSuccess;
  } catch (const CLI::RuntimeError& e) {
    // A command that finished but wants another exit code (e.g. 130 after an interrupt).
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // --help and --version arrive here too, with exit code 0; CLI11 prints them.
    const int code = root.exit(e);
    return code == 0 ? kExitSuccess : kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "toptrace: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const Interrupted& e) {
    std::cerr << "toptrace: " << e.what() << "\n";
    return kExitInterrupted;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user named that cannot be looked up or made (too long a name, a link loop, a
    // file where a folder should be): said as "PATH: reason", and bad input; a failing disk not.
    std::cerr << "toptrace: error: " << filesystem_error_text(e) << "\n";
    return is_bad_path(e.code()) ? kExitBadInput : kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "toptrace: error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace toptrace::app
