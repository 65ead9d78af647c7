# glasssim_analysis_tests: the error metrics against analytic cases (docs/accuracy.md).
add_executable(glasssim_analysis_tests
  body_pieces_test.cpp
  image_error_test.cpp
  run_comparison_test.cpp
  shape_error_test.cpp
  temperature_error_test.cpp
)
target_link_libraries(glasssim_analysis_tests PRIVATE glasssim_analysis GTest::gtest_main
  glasssim_warnings)
gtest_discover_tests(glasssim_analysis_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
