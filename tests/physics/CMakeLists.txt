# Physics world tests. Fast tests (config, contact, predicates, skills) in one executable; the
# whole-episode scenarios (tower, drops, determinism, blow-up) in another, labelled `slow`.
add_executable(test_physics
  scene_config_test.cpp
  scene_layout_test.cpp
  box_contact_test.cpp
  skills_test.cpp
  negated_condition_test.cpp
  stepper_test.cpp
  binding_test.cpp
  crawl_guard_test.cpp
  disturbances_test.cpp
  sleeping_test.cpp
  contract_test.cpp
  random_failure_test.cpp
  failure_draws_test.cpp
  old_scene_files_test.cpp
  support_test.cpp
)
target_link_libraries(test_physics PRIVATE btforge_physics GTest::gtest_main)
target_compile_definitions(test_physics PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_physics TEST_PREFIX physics. DISCOVERY_TIMEOUT 60)

add_executable(test_physics_scenarios
  episode_test.cpp
  step_budget_test.cpp
  recovery_test.cpp
  tick_limit_test.cpp
)
target_link_libraries(test_physics_scenarios PRIVATE btforge_physics btforge_replan GTest::gtest_main)
target_compile_definitions(test_physics_scenarios PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_physics_scenarios TEST_PREFIX physics.scenario. DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS slow)

# The planner's tree in scenes for real tasks (stacked start, 16 mixed bricks): a few seconds.
add_executable(test_physics_scene scene_episode_test.cpp)
target_link_libraries(test_physics_scene PRIVATE btforge_physics btforge_planner GTest::gtest_main)
target_compile_definitions(test_physics_scene PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_physics_scene TEST_PREFIX physics.scene. DISCOVERY_TIMEOUT 60)

# Bricks dropped on every carry come to rest near where they fell: several seconds, `slow`.
add_executable(test_physics_drops drop_rest_test.cpp)
target_link_libraries(test_physics_drops PRIVATE btforge_physics btforge_planner GTest::gtest_main)
target_compile_definitions(test_physics_drops PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_physics_drops TEST_PREFIX physics.drops. DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)

# The contact as a material: restitution and an edge strike, in an isolated Simbody system.
add_executable(test_physics_material material_test.cpp)
target_link_libraries(test_physics_material PRIVATE btforge_physics GTest::gtest_main)
gtest_discover_tests(test_physics_material TEST_PREFIX physics.material. DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)
