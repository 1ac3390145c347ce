add_executable(test_cli cli_test.cpp evolve_resume_test.cpp evolve_scratch_test.cpp tick_budget_test.cpp check_physics_test.cpp plan_search_test.cpp pddl_cli_test.cpp
                        lean_front_test.cpp json_errors_test.cpp messages_test.cpp
                        non_utf8_test.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            BTFORGE_BINARY="$<TARGET_FILE:btforge>")
add_dependencies(test_cli btforge)
if(TARGET btforge_physics)
  target_compile_definitions(test_cli PRIVATE BTFORGE_HAS_PHYSICS=1)
endif()
gtest_discover_tests(test_cli TEST_PREFIX "cli.")

add_executable(test_cli_bounds bounds_test.cpp)
target_link_libraries(test_cli_bounds PRIVATE GTest::gtest_main)
target_compile_definitions(test_cli_bounds PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   BTFORGE_BINARY="$<TARGET_FILE:btforge>")
add_dependencies(test_cli_bounds btforge)
gtest_discover_tests(test_cli_bounds TEST_PREFIX "cli.")

# btforge compare: the report builders through btforge_cli (unit tests), the binary end to end.
add_executable(test_cli_compare compare_test.cpp)
target_link_libraries(test_cli_compare PRIVATE btforge_cli GTest::gtest_main)
target_compile_definitions(test_cli_compare PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    BTFORGE_BINARY="$<TARGET_FILE:btforge>")
add_dependencies(test_cli_compare btforge)
gtest_discover_tests(test_cli_compare TEST_PREFIX "cli.")

# Safe files and honest runs: output paths, run directories, signals, input caps.
add_executable(test_cli_safety safety_test.cpp)
target_link_libraries(test_cli_safety PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_safety PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   BTFORGE_BINARY="$<TARGET_FILE:btforge>")
add_dependencies(test_cli_safety btforge)
gtest_discover_tests(test_cli_safety TEST_PREFIX "cli.")

# The progress line of long commands, on an injected clock.
add_executable(test_cli_progress progress_test.cpp)
target_link_libraries(test_cli_progress PRIVATE btforge_cli GTest::gtest_main)
gtest_discover_tests(test_cli_progress TEST_PREFIX "cli.")

# Everyday use end to end: Ctrl-C, progress, suggestions, pictures of big trees, small edges.
add_executable(test_cli_everyday everyday_test.cpp)
target_link_libraries(test_cli_everyday PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(test_cli_everyday PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_cli_everyday PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     BTFORGE_BINARY="$<TARGET_FILE:btforge>")
add_dependencies(test_cli_everyday btforge)
gtest_discover_tests(test_cli_everyday TEST_PREFIX "cli.")

# A long run's progress lines, waited for: several seconds, `slow`.
add_executable(test_cli_progress_run progress_run_test.cpp)
target_link_libraries(test_cli_progress_run PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(test_cli_progress_run PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_cli_progress_run PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         BTFORGE_BINARY="$<TARGET_FILE:btforge>")
add_dependencies(test_cli_progress_run btforge)
gtest_discover_tests(test_cli_progress_run TEST_PREFIX "cli." PROPERTIES LABELS slow)

# One definition, one name: the disturbance flags every command shares, and every JSON field
# documented in docs/file-formats.md "Run files".
add_executable(test_cli_contract json_fields_test.cpp shared_flags_test.cpp)
target_link_libraries(test_cli_contract PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_contract PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     BTFORGE_BINARY="$<TARGET_FILE:btforge>")
add_dependencies(test_cli_contract btforge)
if(TARGET btforge_physics)
  target_compile_definitions(test_cli_contract PRIVATE BTFORGE_HAS_PHYSICS=1)
endif()
gtest_discover_tests(test_cli_contract TEST_PREFIX "cli.")
