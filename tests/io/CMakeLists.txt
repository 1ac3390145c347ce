# io/: atomic writes (their contract, SIGKILLed writers never leaving a torn file, what happens to
# devices, FIFOs, links and inputs at the path), capped input reading, the run-directory lock.
add_executable(test_io atomic_file_test.cpp atomic_file_kill_test.cpp output_paths_test.cpp run_lock_test.cpp
                       private_directory_test.cpp write_at_offset_test.cpp text_test.cpp)
target_link_libraries(test_io PRIVATE btforge_io GTest::gtest_main)
gtest_discover_tests(test_io TEST_PREFIX "io.")
