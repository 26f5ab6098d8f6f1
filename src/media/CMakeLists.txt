# Media: files users keep (PNG, MP4), hashes, frame sinks.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libavutil libswscale)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # stb_image_write's compressor
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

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
  image_hash.cpp
  image_compare.cpp
  mp4_reader.cpp
  hash_environment.cpp
  hash_library.cpp
  hash_check.cpp
  picture_files.cpp
  parallel.cpp
  hash_folders.cpp
  hash_report.cpp
  check_report.cpp
)
target_link_libraries(toptrace_media
  PUBLIC toptrace_util
  PRIVATE PkgConfig::LIBAV PkgConfig::LIBDEFLATE OpenSSL::Crypto Threads::Threads fmt::fmt
          nlohmann_json::nlohmann_json)
