#include "media/codec_versions.hpp"

#include <fmt/format.h>
#include <link.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/avutil.h>
}

#include <string_view>

namespace toptrace::media {
namespace {

// The path of the loaded shared object whose file name starts with `prefix`, empty if none.
std::string loaded_library(std::string_view prefix) {
  struct Search {
    std::string_view prefix;
    std::string path;
  } search{prefix, {}};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto& s = *static_cast<Search*>(data);
        const std::string_view path = info->dlpi_name ? info->dlpi_name : "";
        const std::size_t slash = path.rfind('/');
        const std::string_view file =
            slash == std::string_view::npos ? path : path.substr(slash + 1);
        if (!file.starts_with(s.prefix)) return 0;
        s.path = std::string(path);
        return 1;  // found: stop
      },
      &search);
  return search.path;
}

}  // namespace

std::string libavcodec_version() {
  const unsigned v = avcodec_version();
  return fmt::format("libavcodec {}.{}.{} (FFmpeg {})", AV_VERSION_MAJOR(v), AV_VERSION_MINOR(v),
                     AV_VERSION_MICRO(v), av_version_info());
}

std::string x264_version() {
  constexpr std::string_view kPrefix = "libx264.so.";
  const std::string path = loaded_library(kPrefix);
  if (path.empty())
    return avcodec_find_encoder_by_name("libx264")
               ? "x264: libavcodec has its libx264 encoder, but no libx264.so.N is loaded"
               : "x264: none (this libavcodec has no libx264 encoder: no H.264 videos)";
  // libx264.so.N: N is X264_BUILD, the core number x264 writes into every stream it encodes.
  const std::string core = path.substr(path.rfind(kPrefix) + kPrefix.size());
  return fmt::format("x264 core {} ({})", core, path);
}

}  // namespace toptrace::media
