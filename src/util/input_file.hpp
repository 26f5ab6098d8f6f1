#pragma once
// The one way toptrace reads a file a user may have given it or put beside its input: a scene,
// figures.toml, a sweep file, a job's result.json, a hash library, a PNG, a glTF, a report's
// record. It opens the file without blocking (O_NONBLOCK, so a FIFO never waits for a writer),
// refuses anything but a regular file (a folder, a FIFO, a device, a socket: a link is followed
// to what it names, so a link to /dev/zero is a character device), and reads at most max_bytes
// (it reads max_bytes + 1 at most, so a file that grows while read, or whose size the file system
// misstates, cannot exceed the limit either). Every refusal is an InputError (exit code 2):
//   PATH: cannot read the WHAT (not a regular file: a FIFO)
//   PATH: cannot read the WHAT (No such file or directory)
//   PATH: cannot read the WHAT: it holds 5009 bytes, expected at most 1000
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace toptrace {

// The limit of a text file a user writes: a scene, figures.toml, a sweep file. 16 MiB holds a
// million-name figures.toml `order`; a scene is a few kB.
inline constexpr std::size_t kMaxTextInputBytes = std::size_t{16} << 20;

// The bytes of `path` (see above). `what` names the file's kind: "scene file", "hash library".
std::string read_input_file(const std::filesystem::path& path, std::size_t max_bytes,
                            std::string_view what);

// The same for a descriptor opened (O_NONBLOCK) by the caller; `head` opens each message
// ("PATH: cannot read the WHAT"). For readers that open otherwise (openat without following a
// link: util/confined_dir.hpp).
std::string read_input_fd(int fd, std::size_t max_bytes, const std::string& head);

// What the file at `path` is when it is not a regular file ("a FIFO", "a folder", "a character
// device", "a block device", "a socket"), following links; nullopt for a regular file or one
// that cannot be looked up. Never opens it.
std::optional<std::string> non_regular_file_kind(const std::filesystem::path& path);

// InputError "PATH: cannot read the WHAT (not a regular file: KIND)" unless `path` is a regular
// file (or cannot be looked up: the reader names that reason). For listings of a folder, which
// must refuse what the reader would.
void require_regular_input_file(const std::filesystem::path& path, std::string_view what);

}  // namespace toptrace
