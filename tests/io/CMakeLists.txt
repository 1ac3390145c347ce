# io::write_file_atomically: its contract, and SIGKILLed writers never leaving a torn file.
add_executable(test_io atomic_file_test.cpp atomic_file_kill_test.cpp)
target_link_libraries(test_io PRIVATE btforge_io GTest::gtest_main)
gtest_discover_tests(test_io TEST_PREFIX "io.")
