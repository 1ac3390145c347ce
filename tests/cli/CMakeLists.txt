add_executable(test_cli cli_test.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            BTFORGE_BINARY="$<TARGET_FILE:btforge>")
add_dependencies(test_cli btforge)
gtest_discover_tests(test_cli)
