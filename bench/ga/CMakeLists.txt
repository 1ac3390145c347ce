# GA scenario benchmark: the ICRA 2022 tower budget, evaluation throughput, cost curves.
add_executable(bench_ga_tower bench_ga_tower.cpp)
target_link_libraries(bench_ga_tower PRIVATE btforge_ga btforge_planner CLI11::CLI11)
target_compile_definitions(bench_ga_tower PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The thesis's experiment table (scratch and seeded rows, symbolic and physics, the merged plot).
if(BTFORGE_PHYSICS)
  add_executable(bench_ga_table bench_ga_table.cpp)
  target_link_libraries(bench_ga_table PRIVATE btforge_physics btforge_ga btforge_planner CLI11::CLI11)
  target_compile_definitions(bench_ga_table PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
