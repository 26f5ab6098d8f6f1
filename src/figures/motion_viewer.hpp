#pragma once
// The page's interactive 3D view of a video: the motion as NAME.glb (gltf/motion_glb.hpp), and
// NAME.viewer.js, a classic script holding the same file in base64 and the numbers the view
// shows (a page opened from file:// may run a <script> but not fetch() a file); and the scripts
// every view shares: three.js r111 from Debian's libjs-three with its licence, and viewer.js.
#include <filesystem>
#include <string>
#include <vector>

namespace toptrace::pipeline {
class SceneRenderer;
}  // namespace toptrace::pipeline

namespace toptrace::figures {

// Writes NAME.glb and NAME.viewer.js into `dir` (each whole or not at all); returns their names
// and, in `summary`, what the glTF holds (gltf::describe).
std::vector<std::string> write_motion_view(const pipeline::SceneRenderer& renderer,
                                           const std::string& name,
                                           const std::filesystem::path& dir, std::string& summary);

// RuntimeError naming the file and the Debian package (libjs-three) when a three.js file the
// view needs is not installed. Checked before a figure set does any work.
void check_viewer_library();

// Copies three.js into dir/three/ (three.min.js, GLTFLoader.js, OrbitControls.js and its
// licence as LICENSE) and writes dir/viewer.js; returns the files' names, relative to `dir`.
std::vector<std::string> write_viewer_scripts(const std::filesystem::path& dir);

}  // namespace toptrace::figures
