#pragma once
// An output must never be one of the command's inputs: `merge OUT A B` with OUT = A would
// replace a segment with the join, `hash --check LIB DIR --report DIR` would write the report
// among the pictures it checks. Compared as the file system sees them (device and inode), so
// another spelling or a link of the same file is caught too.
#include <filesystem>
#include <string>
#include <vector>

namespace toptrace {

// True when both exist and are the same file or folder.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

// True when `inner` exists and is `outer` or lies inside it (links followed as written).
bool same_or_inside(const std::filesystem::path& inner, const std::filesystem::path& outer);

// InputError "WHAT: OUTPUT is also an input (INPUT); choose another output" when `output` is
// one of `inputs`.
void refuse_output_among_inputs(const std::filesystem::path& output,
                                const std::vector<std::filesystem::path>& inputs,
                                const std::string& what);

}  // namespace toptrace
