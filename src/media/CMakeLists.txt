# Media: files users keep (PNG, MP4), hashes, frame sinks.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libavutil libswscale)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)

add_library(toptrace_media STATIC
  png.cpp
  mp4_writer.cpp
  frame_sink.cpp
  encode_pipeline.cpp
  area_resize.cpp
  image_hash.cpp
  image_compare.cpp
)
# util/progress.cpp and util/interrupt.cpp belong to toptrace_util; until src/util/CMakeLists.txt
# lists them they are built here, so nothing is compiled twice either way.
get_target_property(_util_sources toptrace_util SOURCES)
foreach(_file progress.cpp interrupt.cpp)
  if(NOT _file IN_LIST _util_sources)
    target_sources(toptrace_media PRIVATE ${PROJECT_SOURCE_DIR}/src/util/${_file})
  endif()
endforeach()
target_link_libraries(toptrace_media
  PUBLIC toptrace_util
  PRIVATE PkgConfig::LIBAV OpenSSL::Crypto Threads::Threads)
