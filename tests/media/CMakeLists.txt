# Media tests: MP4s decoded back with libav, frame sinks, hashes, progress and interrupts.
add_library(toptrace_media_testing STATIC synthetic_frames.cpp mp4_probe.cpp)
target_link_libraries(toptrace_media_testing PUBLIC toptrace_media PkgConfig::LIBAV GTest::gtest toptrace_warnings)

toptrace_add_test(media_mp4_tests SOURCES mp4_writer_test.cpp LIBS toptrace_media_testing)
toptrace_add_test(media_pipeline_tests SOURCES encode_pipeline_test.cpp LIBS toptrace_media_testing)
