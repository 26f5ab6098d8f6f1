#pragma once
// A figure set small enough for the tests that run `figures` many times (write faults, a user's
// folder): the paper's Fig. "frequency" (a) and, with `video`, its sleeping-top video cut to
// 0.4 s of 64×48 at 10 fps (MP4, glTF, NAME.viewer.js, viewer.js and three/).
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "temp_dir.hpp"

namespace toptrace::testing {

// Writes the set's scene files into `scenes` (made if missing); returns it.
inline std::filesystem::path write_small_figure_set(const std::filesystem::path& scenes,
                                                    bool video) {
  std::filesystem::create_directories(scenes);
  std::filesystem::copy_file(kSourceDir / "scenes/paper/fig-frequency-a.toml",
                             scenes / "fig-frequency-a.toml");
  if (video) {
    std::string text = read_file(kSourceDir / "scenes/paper/video-sleeping.toml");
    for (const auto& [from, to] :
         {std::pair{"duration = 10.0", "duration = 0.4"},
          std::pair{"size = \"1280x720\"", "size = \"64x48\""}, std::pair{"fps = 60", "fps = 10"}})
      text.replace(text.find(from), std::string(from).size(), to);
    std::ofstream(scenes / "video-sleeping.toml") << text;
  }
  return scenes;
}

}  // namespace toptrace::testing
