add_executable(btforge_bt_tests
  test_executor.cpp
  test_genome.cpp
  test_formats.cpp
  test_xml_btcpp_rules.cpp
  test_properties.cpp
  test_deep_trees.cpp
  test_trace.cpp
  test_format_limits.cpp
  test_negated_leaf.cpp
  test_tree_edit.cpp
)
target_link_libraries(btforge_bt_tests PRIVATE btforge_bt GTest::gtest_main tinyxml2::tinyxml2)
# Tests read files under tests/data.
target_compile_definitions(btforge_bt_tests PRIVATE BTFORGE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
gtest_discover_tests(btforge_bt_tests TEST_PREFIX "bt." DISCOVERY_TIMEOUT 60)
