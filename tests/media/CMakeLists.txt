# Media tests: MP4s decoded back with libav, frame sinks, hashes, progress and interrupts.
find_package(OpenSSL REQUIRED)  # imported targets are per directory
find_package(CLI11 REQUIRED)

add_library(toptrace_media_testing STATIC synthetic_frames.cpp mp4_probe.cpp)
target_include_directories(toptrace_media_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(toptrace_media_testing PUBLIC toptrace_media PkgConfig::LIBAV GTest::gtest toptrace_warnings)

toptrace_add_test(media_mp4_tests SOURCES mp4_writer_test.cpp LIBS toptrace_media_testing)
toptrace_add_test(media_pipeline_tests SOURCES encode_pipeline_test.cpp LIBS toptrace_media_testing)
toptrace_add_test(media_hash_tests SOURCES image_hash_test.cpp image_compare_test.cpp golden_check_test.cpp
                  LIBS toptrace_media_testing OpenSSL::Crypto)
toptrace_add_test(media_util_tests SOURCES progress_test.cpp interrupt_test.cpp LIBS toptrace_media)
# The hash command lives in toptrace_app (built only with the app layer).
if(TARGET toptrace_app)
  toptrace_add_test(media_hash_command_tests SOURCES hash_command_test.cpp
                    LIBS toptrace_app toptrace_media_testing)
endif()
