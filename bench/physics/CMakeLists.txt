# Physics scenario benchmark: real-time factor of tower episodes (without and with drops) and
# the reliability scenario (the planner's tree, the thesis's reactive tree and an open-loop
# sequence under drops).
# The root CMakeLists adds it with: add_subdirectory(bench/physics) (or from bench/CMakeLists.txt:
# add_subdirectory(physics)), when BTFORGE_PHYSICS is on.
add_executable(bench_physics bench_physics.cpp)
target_link_libraries(bench_physics PRIVATE btforge_physics btforge_replan)
target_compile_definitions(bench_physics PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
