#pragma once
// The caption a scene of the figure set opens with, as comment lines:
//   # Fig. "Awak_1": "Trajectory of the axis R3(t) ..."      (the paper's label and caption)
//   # Shows: the trace of R3 from θ = 0 to θmax (an19), reached at the time of (an16).
//   # (more lines of the same sentence, or more sentences)
// A video's first line reads  # Video: "what it shows"  instead.
#include <filesystem>
#include <string>

namespace toptrace::figures {

struct SceneCaption {
  std::string label;    // "Awak_1" (empty for a video)
  std::string caption;  // the quoted text of the first line
  std::string shows;    // the rest of the comment block, joined into one paragraph
};

// Reads the leading comment block of `scene_file`. InputError naming the file and what the first
// line should look like when it is missing or malformed.
SceneCaption read_scene_caption(const std::filesystem::path& scene_file);

}  // namespace toptrace::figures
