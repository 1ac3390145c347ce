add_executable(test_replan replan_test.cpp)
target_link_libraries(test_replan PRIVATE btforge_replan GTest::gtest_main)
# The planner tests' fixtures (loading a domain, random STRIPS tasks).
target_include_directories(test_replan PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner)
target_compile_definitions(test_replan PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_replan TEST_PREFIX "replan.")
