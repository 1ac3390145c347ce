# The conformance benchmark: the symbolic world against the physics world, tree by tree
# (bench/RESULTS.md, "Conformance"), and the calibration of the symbolic timings.
add_executable(bench_conformance bench_conformance.cpp)
target_link_libraries(bench_conformance PRIVATE btforge_physics btforge_ga btforge_planner CLI11::CLI11)
target_compile_definitions(bench_conformance PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
