# Physics world tests. Fast tests (config, contact, predicates, skills) in one executable; the
# whole-episode scenarios (tower, drops, determinism, blow-up) in another, labelled `slow`.
add_executable(physics_tests
  scene_config_test.cpp
  scene_layout_test.cpp
  box_contact_test.cpp
  skills_test.cpp
  negated_condition_test.cpp
  stepper_test.cpp
)
target_link_libraries(physics_tests PRIVATE btforge_physics GTest::gtest_main)
target_compile_definitions(physics_tests PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(physics_tests TEST_PREFIX physics. DISCOVERY_TIMEOUT 60)

add_executable(physics_scenario_tests
  episode_test.cpp
  step_budget_test.cpp
  recovery_test.cpp
)
target_link_libraries(physics_scenario_tests PRIVATE btforge_physics btforge_planner GTest::gtest_main)
target_compile_definitions(physics_scenario_tests PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(physics_scenario_tests TEST_PREFIX physics.scenario. DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS slow)

# The planner's tree in scenes for real tasks (stacked start, 16 mixed bricks): a few seconds.
add_executable(physics_scene_tests scene_episode_test.cpp)
target_link_libraries(physics_scene_tests PRIVATE btforge_physics btforge_planner GTest::gtest_main)
target_compile_definitions(physics_scene_tests PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(physics_scene_tests TEST_PREFIX physics.scene. DISCOVERY_TIMEOUT 60)
