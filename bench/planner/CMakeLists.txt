# Planner benchmarks: Google Benchmark hot paths and the Blocksworld scenario table.
add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE btforge_planner btforge_test_support benchmark::benchmark)
target_compile_definitions(bench_planner PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_planner_blocksworld bench_planner_blocksworld.cpp)
target_link_libraries(bench_planner_blocksworld PRIVATE btforge_planner btforge_test_support)
target_include_directories(bench_planner_blocksworld PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_planner_blocksworld PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The STRIPS suite: solved, time, plan length, tree size per domain.
add_executable(bench_planner_suite bench_planner_suite.cpp)
target_link_libraries(bench_planner_suite PRIVATE btforge_planner btforge_test_support)
target_include_directories(bench_planner_suite PRIVATE ${PROJECT_SOURCE_DIR})

# The PDDL reader's time and peak memory on one pair of files (bench/planner/pddl_reader_scale.sh).
add_executable(bench_pddl_read bench_pddl_read.cpp)
target_link_libraries(bench_pddl_read PRIVATE btforge_model)
target_include_directories(bench_pddl_read PRIVATE ${PROJECT_SOURCE_DIR})

# One greedy search with options from the command line (studying the complete search's stages).
add_executable(greedy_probe greedy_probe.cpp)
target_link_libraries(greedy_probe PRIVATE btforge_planner)
target_include_directories(greedy_probe PRIVATE ${PROJECT_SOURCE_DIR})
