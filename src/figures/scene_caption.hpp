#pragma once
// The caption a scene of the figure set opens with, as comment lines:
//   # Fig. "Awak_1": "Trajectory of the axis R3(t) ..."      (the paper's label and caption)
//   # Shows: the trace of R3 from θ = 0 to θmax (an19), reached at the time of (an16).
//   # (more lines of the same sentence, or more sentences)
// A video's first line reads  # Video: "what it shows"  instead.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace toptrace::figures {

struct SceneCaption {
  std::string label;    // "Awak_1" (empty for a video)
  std::string caption;  // the quoted text of the first line
  std::string shows;    // the rest of the comment block, joined into one paragraph
};

// The longest caption line, label and "Shows" paragraph (the paper's longest are 242, 6 and 555
// bytes): InputError "FILE:LINE:1: ..." beyond.
inline constexpr std::size_t kMaxCaptionLineBytes = 2000;
inline constexpr std::size_t kMaxCaptionLabelBytes = 100;
inline constexpr std::size_t kMaxCaptionShowsBytes = 8000;

// Reads the leading comment block of `scene_file`. InputError naming the file and what the first
// line should look like when it is missing or malformed. Linear in the text: a hand-written
// reader of the one-line grammar, no regex.
SceneCaption read_scene_caption(const std::filesystem::path& scene_file);
// The same for the scene's text in memory; `name` stands for the file in messages.
SceneCaption parse_scene_caption(std::string_view text, const std::string& name);

}  // namespace toptrace::figures
