add_executable(test_viewer recorder_test.cpp page_test.cpp)
target_link_libraries(test_viewer PRIVATE btforge_viewer GTest::gtest_main)
target_compile_definitions(test_viewer PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_viewer TEST_PREFIX "viewer.")

# Headless Chromium drives the pages (each start costs seconds): labelled slow, so the sanitizer
# run leaves them out; `make test` runs them. They skip, saying why, when Chromium is missing.
add_executable(test_viewer_browser browser_test.cpp)
target_link_libraries(test_viewer_browser PRIVATE btforge_viewer GTest::gtest_main)
target_compile_definitions(test_viewer_browser PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       BTFORGE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
if(TARGET btforge_physics)
  target_compile_definitions(test_viewer_browser PRIVATE BTFORGE_HAS_PHYSICS=1)
endif()
gtest_discover_tests(test_viewer_browser TEST_PREFIX "viewer." PROPERTIES LABELS slow TIMEOUT 600)

# The commands end to end: run --record, show --format html, show --depth.
btforge_command_test(test_viewer_cli record_cli_test.cpp)

# Recording changes no episode: 20 seeds and both worlds, a process per run (slow).
btforge_command_test(test_viewer_same record_same_test.cpp SLOW)
