# Media: MP4s decoded back with libav, frame sinks, PNG, thumbnails.
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # inflates PNGs in png_test

# Helpers other test folders use too (regression, golden, app): synthetic frames, an MP4
# prober, the small MP4 the media tests encode.
add_library(toptrace_media_testing STATIC synthetic_frames.cpp mp4_probe.cpp small_mp4.cpp)
target_include_directories(toptrace_media_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                         ${PROJECT_SOURCE_DIR}/tests/testing)
target_link_libraries(toptrace_media_testing PUBLIC toptrace_media PkgConfig::LIBAV GTest::gtest toptrace_warnings)

toptrace_add_test(media_tests
  SOURCES mp4_writer_test.cpp mp4_segments_test.cpp encode_pipeline_test.cpp mp4_reader_test.cpp
          png_test.cpp png_sequence_sink_test.cpp x264_tuning_test.cpp rgba_to_yuv420_test.cpp
          thumbnail_test.cpp
  LIBS toptrace_media_testing PkgConfig::LIBDEFLATE)
