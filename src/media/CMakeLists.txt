# Media: files users keep (PNG, MP4), frame sinks, thumbnails, SHA-256.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libavutil libswscale)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # stb_image_write's compressor
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)

add_library(toptrace_media STATIC
  png.cpp
  mp4_writer.cpp
  codec_versions.cpp
  rgba_to_yuv420.cpp
  mp4_segments.cpp
  x264_tuning.cpp
  frame_sink.cpp
  png_sequence_sink.cpp
  encode_pipeline.cpp
  area_resize.cpp
  thumbnail.cpp
  sha256.cpp
  mp4_reader.cpp
)
target_link_libraries(toptrace_media
  PUBLIC toptrace_util
  PRIVATE PkgConfig::LIBAV PkgConfig::LIBDEFLATE OpenSSL::Crypto Threads::Threads fmt::fmt)
