# Regression: image hashes and comparisons, hash libraries, folders checked against them and the
# HTML reports (`toptrace hash`, tests/golden). Above media (PNG, MP4, thumbnails) and render (the
# GL an environment records).
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(toptrace_regression STATIC
  image_hash.cpp
  image_compare.cpp
  hash_environment.cpp
  gl_environment.cpp
  hash_library.cpp
  baseline_check.cpp
  picture_files.cpp
  folder_hashes.cpp
  library_record.cpp
  folder_check.cpp
  report_rows.cpp
  report_folder.cpp
  failure_report.cpp
  folder_check_page.cpp
)
target_link_libraries(toptrace_regression
  PUBLIC toptrace_media toptrace_util
  PRIVATE toptrace_render toptrace_options fmt::fmt nlohmann_json::nlohmann_json)
