#pragma once
// The exit codes of `toptrace` (documented in docs/scenes.md and the README).
namespace toptrace::app {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;   // anything the input did not cause: I/O, GL, a bug
inline constexpr int kExitBadInput = 2;  // a bad scene file or command-line argument (InputError)
// SIGINT/SIGTERM stopped the command: every file at a final path is complete (an animation keeps
// its frames so far; a segment, a library, a report, a joined video are whole or absent).
inline constexpr int kExitInterrupted = 130;

}  // namespace toptrace::app
