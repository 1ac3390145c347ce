add_executable(test_ga
  mutation_test.cpp
  crossover_test.cpp
  selection_test.cpp
  random_genome_test.cpp
  config_test.cpp
  evaluation_test.cpp
  distance_test.cpp
  evolve_test.cpp
  checkpoint_test.cpp
  checkpoint_validation_test.cpp
)
target_link_libraries(test_ga PRIVATE btforge_ga btforge_planner btforge_io GTest::gtest_main)
target_compile_definitions(test_ga PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_ga TEST_PREFIX "ga." DISCOVERY_TIMEOUT 60)
