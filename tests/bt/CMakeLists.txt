add_executable(test_bt
  executor_test.cpp
  genome_test.cpp
  formats_test.cpp
  xml_btcpp_rules_test.cpp
  properties_test.cpp
  deep_trees_test.cpp
  trace_test.cpp
  format_limits_test.cpp
  negated_leaf_test.cpp
  tree_edit_test.cpp
  ids_test.cpp
  xml_ports_test.cpp
)
# The id tables' checks (BTFORGE_CHECKED_IDS, btforge/bt/ids.hpp) stay on here in every build.
set_source_files_properties(ids_test.cpp PROPERTIES COMPILE_OPTIONS "-UNDEBUG;-DBTFORGE_CHECKED_IDS")
target_link_libraries(test_bt PRIVATE btforge_bt GTest::gtest_main tinyxml2::tinyxml2)
# Tests read files under tests/data.
target_compile_definitions(test_bt PRIVATE BTFORGE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
gtest_discover_tests(test_bt TEST_PREFIX "bt." DISCOVERY_TIMEOUT 60)
