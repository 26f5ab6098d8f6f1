#pragma once
// The libavcodec and x264 this process runs with (not the headers it was built against), for
// `toptrace --version`: what a bug report about a video needs.
#include <string>

namespace toptrace::media {

// "libavcodec 59.37.100 (FFmpeg 5.1.6-0+deb12u1)": avcodec_version() and av_version_info().
std::string libavcodec_version();

// "x264 core 164 (/lib/x86_64-linux-gnu/libx264.so.164)": the core (API) number of the libx264
// loaded in this process, from its file name, which libavcodec's libx264 encoder runs; or why
// there is none.
std::string x264_version();

}  // namespace toptrace::media
