add_executable(test_planner
  domains_test.cpp
  analysis_test.cpp
  limits_test.cpp
  tree_shape_test.cpp
  search_test.cpp
  heuristics_test.cpp
  ticker_test.cpp
  livelock_test.cpp
  agenda_test.cpp
  success_means_goal_test.cpp
  plan_tree_test.cpp
  costs_test.cpp
  invariant_property_test.cpp
  exhaustive_test.cpp
  explore_pass_test.cpp
  failure_closure_test.cpp
  neighbourhood_test.cpp
  expansion_work_test.cpp
  disjunctive_landmarks_test.cpp
  pabt_compiled_test.cpp
)
target_link_libraries(test_planner PRIVATE btforge_planner btforge_test_support GTest::gtest_main)
target_compile_definitions(test_planner PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_planner TEST_PREFIX "planner.")

# Random Blocksworld, 4 to 50 blocks, many seeds: the big sizes are slow scenario tests; PA-BT's
# opportunistic achievers against the Blocksworld optimum.
add_executable(test_planner_blocksworld blocksworld_test.cpp opportunistic_test.cpp pabt_budget_test.cpp)
target_link_libraries(test_planner_blocksworld PRIVATE btforge_planner btforge_test_support GTest::gtest_main)
target_compile_definitions(test_planner_blocksworld PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_planner_blocksworld TEST_PREFIX "planner." TEST_FILTER "-*Slow*")
gtest_discover_tests(test_planner_blocksworld TEST_PREFIX "planner." TEST_FILTER "*Slow*" TEST_SUFFIX ".slow" PROPERTIES LABELS slow)

# ADL and derived predicates end to end: the planner on invented tasks, plans checked by an
# independent interpreter.
add_executable(test_planner_adl adl_plan_test.cpp derived_plan_test.cpp pabt_conditional_test.cpp)
target_link_libraries(test_planner_adl PRIVATE btforge_planner btforge_model btforge_bt GTest::gtest_main)
target_compile_definitions(test_planner_adl PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_planner_adl TEST_PREFIX "planner." DISCOVERY_TIMEOUT 60)
