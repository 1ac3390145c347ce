add_executable(test_model
  loader_test.cpp
  strips_world_test.cpp
  bad_corpus_test.cpp
  grounding_test.cpp
  domains_test.cpp
  property_test.cpp
  pddl_bad_corpus_test.cpp
  pddl_test.cpp
  pddl_scale_test.cpp
  reachability_test.cpp
  yaml_language_test.cpp
  yaml_location_test.cpp
  reader_folders_test.cpp
  adl_test.cpp
  derived_test.cpp
  yaml_conditions_test.cpp
  ground_truths_test.cpp
  pddl_messages_test.cpp
  yaml_writer_test.cpp
)
target_link_libraries(test_model PRIVATE btforge_model btforge_bt btforge_test_support GTest::gtest_main)
target_compile_definitions(test_model PRIVATE
  BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BTFORGE_MODEL_BAD_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad"
  BTFORGE_MODEL_BAD_PDDL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad_pddl")
gtest_discover_tests(test_model TEST_PREFIX "model." DISCOVERY_TIMEOUT 60)
