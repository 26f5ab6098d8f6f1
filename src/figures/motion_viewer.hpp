#pragma once
// The page's interactive 3D view of a video: the motion as NAME.glb (gltf/motion_glb.hpp), and
// NAME.viewer.js, a classic script holding the same file in base64 and the numbers the view
// shows (a page opened from file:// may run a <script> but not fetch() a file); and the scripts
// every view shares: three.js r111 from Debian's libjs-three with its licence, and viewer.js.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace toptrace::pipeline {
class SceneRenderer;
}  // namespace toptrace::pipeline

namespace toptrace::figures {

// The names write_motion_view writes: NAME.glb, NAME.viewer.js.
std::vector<std::string> motion_view_files(const std::string& name);

// Writes NAME.glb and NAME.viewer.js into `dir` (each whole or not at all); returns their names
// and, in `summary`, what the glTF holds (gltf::describe).
std::vector<std::string> write_motion_view(const pipeline::SceneRenderer& renderer,
                                           const std::string& name,
                                           const std::filesystem::path& dir, std::string& summary);

// Writes NAME.viewer.js into `dir` (whole or not at all): `glb`, the bytes of the NAME.glb the
// renderer wrote beside it, and the numbers the view shows.
void write_viewer_data(const pipeline::SceneRenderer& renderer, const std::string& name,
                       const std::filesystem::path& dir, const std::vector<std::uint8_t>& glb);

// RuntimeError naming the file and the Debian package (libjs-three) when a three.js file the
// view needs is not installed. Checked before a figure set does any work.
void check_viewer_library();

// The folder of the set that holds the copy of three.js.
inline constexpr const char* kViewerLibraryFolder = "three";

// The names write_viewer_scripts writes, relative to the set's folder, in its order:
// three/three.min.js, three/GLTFLoader.js, three/OrbitControls.js, three/LICENSE, viewer.js.
std::vector<std::string> viewer_script_files();

// Copies three.js into `library_dir` (the set's three/: three.min.js, GLTFLoader.js,
// OrbitControls.js and its licence as LICENSE) and writes dir/viewer.js, each confined to its
// folder; returns viewer_script_files().
std::vector<std::string> write_viewer_scripts(const std::filesystem::path& dir,
                                              const std::filesystem::path& library_dir);

}  // namespace toptrace::figures
