# Regression: image hashes and comparisons, hash libraries, folders recorded and checked, the
# reports' pages.
find_package(OpenSSL REQUIRED)  # image_hash_test checks pixel_sha256 against a one-shot digest
find_package(nlohmann_json 3 REQUIRED)
toptrace_add_test(regression_tests
  SOURCES image_hash_test.cpp image_compare_test.cpp golden_check_test.cpp hash_library_test.cpp
          baseline_check_test.cpp picture_files_test.cpp folder_check_test.cpp
          report_rows_test.cpp
  LIBS toptrace_regression toptrace_media_testing OpenSSL::Crypto nlohmann_json::nlohmann_json)
