// app/commands.hpp is the one list of commands: `toptrace --help` lists exactly its commands in
// its order with their specs' descriptions, each command's --help has every flag of its spec,
// toptrace(1) has a subsection for each and no other, the bash completion offers exactly them, and
// the drawing module, loaded and called as the executable calls it, answers every --help byte for
// byte as the executable does (so the two parse the same commands and flags).
#include <dlfcn.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/draw_module.hpp"
#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;

const fs::path kRegistryBinaryDir = TOPTRACE_BINARY_DIR;

// The lines of `text` that `block` (e.g. "Subcommands:") heads: up to the next unindented line.
std::vector<std::string> help_block(const std::string& text, const std::string& block) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  bool on = false;
  for (std::string line; std::getline(in, line);) {
    if (line == block) {
      on = true;
    } else if (on && (line.empty() || line[0] != ' ')) {
      break;
    } else if (on) {
      lines.push_back(line);
    }
  }
  return lines;
}

// The first word of each line.
std::vector<std::string> first_words(const std::vector<std::string>& lines) {
  std::vector<std::string> words;
  for (const std::string& line : lines) {
    std::istringstream in(line);
    std::string word;
    in >> word;
    words.push_back(word);
  }
  return words;
}

// Every (names, description) the registry gives the commands, in --help order.
struct RegisteredCommand {
  std::string name;
  std::string description;
  std::vector<std::string> flag_names;  // "-o", "--output-dir", "scenes", ...
};
template <class... Cmd>
std::vector<RegisteredCommand> registered(CommandList<Cmd...>) {
  std::vector<RegisteredCommand> out;
  const auto add = [&out](const auto& spec) {
    RegisteredCommand c{spec.name, spec.description, {}};
    for (const auto& flag : spec.flags) {
      std::istringstream names(flag.names);
      for (std::string name; std::getline(names, name, ',');) c.flag_names.push_back(name);
    }
    out.push_back(c);
  };
  (add(Cmd::spec()), ...);
  return out;
}

TEST(CommandRegistry, HelpListsExactlyTheRegisteredCommandsInOrder) {
  const std::vector<RegisteredCommand> commands = registered(Commands{});
  ASSERT_EQ(command_names(Commands{}).size(), commands.size());
  ASSERT_GE(commands.size(), 8u);  // check, simulate, table1, render, figures, sweep, merge, hash
  const RunResult help = run_toptrace("--help");
  ASSERT_EQ(help.exit_code, 0) << help.err;
  const std::vector<std::string> lines = help_block(help.out, "Subcommands:");
  EXPECT_EQ(first_words(lines), command_names(Commands{})) << help.out;
  for (std::size_t i = 0; i < std::min(lines.size(), commands.size()); ++i)
    EXPECT_NE(lines[i].find(commands[i].description), std::string::npos) << lines[i] << "\n"
                                                                         << commands[i].description;
  for (const RegisteredCommand& c : commands) {
    const RunResult own = run_toptrace(c.name + " --help");
    ASSERT_EQ(own.exit_code, 0) << c.name << "\n" << own.err;
    EXPECT_EQ(own.out.substr(0, own.out.find('\n')), c.description) << own.out;
    EXPECT_NE(own.out.find("Usage: toptrace " + c.name + " "), std::string::npos) << own.out;
    for (const std::string& flag : c.flag_names)
      EXPECT_TRUE(std::regex_search(
          own.out, std::regex("(^|[ ,])" + flag + "([ ,]|$)", std::regex::multiline)))
          << c.name << " --help has no " << flag << ":\n"
          << own.out;
  }
}

TEST(CommandRegistry, ManPageAndCompletionHaveExactlyTheRegisteredCommands) {
  const fs::path page = kRegistryBinaryDir / "help" / "toptrace.1";
  const fs::path completion = kRegistryBinaryDir / "help" / "toptrace.bash";
  ASSERT_TRUE(fs::exists(completion)) << completion << " (target toptrace_help_files)";
  const std::string script = read_file(completion);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(script, m, std::regex("\n_toptrace_commands='([^']*)'\n")))
      << script.substr(0, 400);
  std::string expected;
  for (const std::string& name : command_names(Commands{}))
    expected += (expected.empty() ? "" : " ") + name;
  EXPECT_EQ(m[1].str(), expected);

  if (!fs::exists(page)) GTEST_SKIP() << page << " was not made (no help2man when configured)";
  const std::string text = read_file(page);
  std::vector<std::string> sections;
  const std::regex subsection("\n\\.SS \"toptrace ([a-z0-9-]+)\"");
  for (auto s = std::sregex_iterator(text.begin(), text.end(), subsection);
       s != std::sregex_iterator(); ++s)
    sections.push_back((*s)[1]);
  EXPECT_EQ(sections, command_names(Commands{}));
}

// What `fn` writes to standard output (file descriptor 1, where CLI11's std::cout goes).
template <class Fn>
std::string stdout_of(const Fn& fn) {
  const TempDir dir("registry-stdout");
  const fs::path file = dir / "out";
  std::cout.flush();
  std::fflush(stdout);
  const int saved = ::dup(1);
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  EXPECT_GE(fd, 0);
  ::dup2(fd, 1);
  ::close(fd);
  fn();
  std::cout.flush();
  std::fflush(stdout);
  ::dup2(saved, 1);
  ::close(saved);
  return read_file(file);
}

TEST(CommandRegistry, TheDrawingModuleParsesTheSameCommandsAsTheExecutable) {
  const fs::path module = kRegistryBinaryDir / kDrawModuleFile;
  const std::unique_ptr<void, int (*)(void*)> handle(
      dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE), dlclose);
  ASSERT_TRUE(handle) << dlerror();
  const auto entry = reinterpret_cast<DrawEntry>(dlsym(handle.get(), kDrawEntryName));
  ASSERT_TRUE(entry) << dlerror();
  std::vector<std::string> helps = {"--help"};
  for (const std::string& name : command_names(Commands{})) helps.push_back(name + " --help");
  for (const std::string& args : helps) {
    const RunResult executable = run_toptrace(args);
    ASSERT_EQ(executable.exit_code, 0) << args << "\n" << executable.err;
    std::vector<std::string> words = {"toptrace"};
    std::istringstream in(args);
    for (std::string w; in >> w;) words.push_back(w);
    std::vector<const char*> argv;
    for (const std::string& w : words) argv.push_back(w.c_str());
    int code = -1;
    const std::string out =
        stdout_of([&] { code = entry(static_cast<int>(argv.size()), argv.data()); });
    EXPECT_EQ(code, 0) << args;
    EXPECT_EQ(out, executable.out) << "toptrace " << args << ": the module's help differs";
  }
}

}  // namespace
}  // namespace toptrace::app
