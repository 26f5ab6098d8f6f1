#pragma once
// Errors that cross layers. InputError is the user's to fix (exit code 2), Interrupted a signal's
// (exit code 130); anything else is ours or the machine's (exit code 1).
#include <stdexcept>
#include <string>

namespace toptrace {

// Bad input: a scene file, a command-line argument, an output path. The message already names
// where (file:line:column, key path) and what was found and expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Something failed that the input did not cause: a GL context, a codec, a write.
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// SIGINT or SIGTERM stopped a command before its work was whole (exit code 130). The message
// says what was kept; nothing incomplete is left at a final path (util/interrupt.hpp).
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws InputError(message) unless condition holds. For checks on user-supplied values.
void require_input(bool condition, const std::string& message);

}  // namespace toptrace
