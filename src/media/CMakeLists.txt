# Media: files users keep (PNG, MP4), hashes.
add_library(toptrace_media STATIC
  png.cpp
)
target_link_libraries(toptrace_media PUBLIC toptrace_util)
