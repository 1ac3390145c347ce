# GA scenario benchmark (issue 5): the ICRA 2022 tower budget, evaluation throughput, cost curves.
add_executable(bench_ga_tower bench_ga_tower.cpp)
target_link_libraries(bench_ga_tower PRIVATE btforge_ga btforge_planner CLI11::CLI11)
target_compile_definitions(bench_ga_tower PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
