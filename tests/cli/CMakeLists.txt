# Each program runs the btforge binary (btforge_command_test, tests/CMakeLists.txt).
btforge_command_test(test_cli cli_test.cpp evolve_resume_test.cpp evolve_scratch_test.cpp tick_budget_test.cpp
                     check_physics_test.cpp plan_search_test.cpp pddl_cli_test.cpp lean_front_test.cpp
                     json_errors_test.cpp messages_test.cpp non_utf8_test.cpp numbers_as_written_test.cpp)

btforge_command_test(test_cli_bounds bounds_test.cpp)

# btforge compare: the report builders through btforge_cli (unit tests), the binary end to end.
btforge_command_test(test_cli_compare compare_test.cpp LIBS btforge_cli)

# Safe files and honest runs: output paths, run directories, signals, input caps.
btforge_command_test(test_cli_safety safety_test.cpp)

# The progress line of long commands, on an injected clock.
add_executable(test_cli_progress progress_test.cpp)
target_link_libraries(test_cli_progress PRIVATE btforge_cli GTest::gtest_main)
gtest_discover_tests(test_cli_progress TEST_PREFIX "cli.")

# Everyday use end to end: Ctrl-C, progress, suggestions, pictures of big trees, small edges.
btforge_command_test(test_cli_everyday everyday_test.cpp)

# A long run's progress lines, waited for: several seconds, `slow`.
btforge_command_test(test_cli_progress_run progress_run_test.cpp SLOW)

# One definition, one name: the disturbance flags every command shares, and every JSON field
# documented in docs/file-formats.md "Run files".
btforge_command_test(test_cli_contract json_fields_test.cpp shared_flags_test.cpp)
