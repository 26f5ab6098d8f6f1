#pragma once
// The exit codes of `toptrace` (documented in docs/scenes.md and the README).
namespace toptrace::app {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;   // anything the input did not cause: I/O, GL, a bug
inline constexpr int kExitBadInput = 2;  // a bad scene file or command-line argument (InputError)
inline constexpr int kExitInterrupted =
    130;  // SIGINT/SIGTERM stopped an animation; outputs are complete

}  // namespace toptrace::app
