#pragma once
// Output paths named in scene files are relative to the output folder chosen on the command line.
#include <filesystem>
#include <string_view>

namespace toptrace::scene {

// output_dir / relative, after refusing an empty path, an absolute path (or one with a root
// name) and any ".." component: a scene cannot write outside the output folder. `where` opens
// the InputError message, e.g. "scene.toml:12:8: output[0].file".
std::filesystem::path resolve_output_path(const std::filesystem::path& output_dir,
                                          std::string_view relative, std::string_view where);

}  // namespace toptrace::scene
