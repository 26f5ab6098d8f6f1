# Media: MP4s decoded back with libav, frame sinks, PNG, hashes and comparisons.
find_package(OpenSSL REQUIRED)  # imported targets are per directory
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # inflates PNGs in png_test

# Helpers other test folders use too (golden, app): synthetic frames, an MP4 prober, the small
# MP4 the media tests encode.
add_library(toptrace_media_testing STATIC synthetic_frames.cpp mp4_probe.cpp small_mp4.cpp)
target_include_directories(toptrace_media_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                         ${PROJECT_SOURCE_DIR}/tests/testing)
target_link_libraries(toptrace_media_testing PUBLIC toptrace_media PkgConfig::LIBAV GTest::gtest toptrace_warnings)

find_package(nlohmann_json 3 REQUIRED)
toptrace_add_test(media_tests
  SOURCES mp4_writer_test.cpp mp4_segments_test.cpp encode_pipeline_test.cpp image_hash_test.cpp image_compare_test.cpp
          golden_check_test.cpp hash_library_test.cpp hash_check_test.cpp mp4_reader_test.cpp
          picture_files_test.cpp hash_folders_test.cpp hash_report_test.cpp png_test.cpp
          png_sequence_sink_test.cpp x264_tuning_test.cpp rgba_to_yuv420_test.cpp
  LIBS toptrace_media_testing OpenSSL::Crypto nlohmann_json::nlohmann_json PkgConfig::LIBDEFLATE)
