#pragma once
// Paths read from files and flags that must stay inside a folder: a scene's [[output]] file, a
// job's outputs in its result.json, a hash library's thumbnails. One rule for all of them, so a
// name that one reader refuses no other accepts.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace toptrace {

// The most a file system takes: bytes in one name (NAME_MAX) and in a whole path (PATH_MAX
// less room for the folder it goes into).
inline constexpr std::size_t kMaxNameBytes = 255;
inline constexpr std::size_t kMaxRelativePathBytes = 1024;

// Why `text` is not a relative path inside a folder, or nothing: empty, absolute (or with a root
// name), a ".." component, a control character or NUL, a name over kMaxNameBytes - reserve (the
// bytes a writer appends to a name, e.g. a temporary suffix), or over kMaxRelativePathBytes. The
// text reads after "found \"...\", " ("expected a path relative to the folder (no '..')").
std::optional<std::string> relative_path_problem(std::string_view text, std::size_t reserve = 0);

}  // namespace toptrace
