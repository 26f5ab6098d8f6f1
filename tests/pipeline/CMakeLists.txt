# Pipeline: the files a render job writes are the frames viz composes, and the golden library's.
toptrace_add_test(pipeline_tests
  SOURCES render_job_test.cpp golden_frames_are_written_frames_test.cpp
  LIBS toptrace_pipeline toptrace_golden toptrace_media_testing)
