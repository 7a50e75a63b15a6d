# Run records and their metrics against the paper's Tables I and II, the
# reports (CSV, JSON lines, Markdown tables) and the progress display.
add_executable(trial_tests record_test.cpp report_test.cpp progress_test.cpp attempt_test.cpp)
target_link_libraries(trial_tests PRIVATE binpick::trial binpick::synthetic GTest::gtest GTest::gtest_main binpick_warnings)
gtest_discover_tests(trial_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
