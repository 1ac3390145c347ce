# Google Benchmark programs for hot paths; scenario benchmarks live in their own folders.
add_executable(bench_bt bench_bt.cpp)
target_link_libraries(bench_bt PRIVATE btforge_sim btforge_model btforge_bt benchmark::benchmark)
target_compile_definitions(bench_bt PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(scenario planner physics ga mpi grounding conformance)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${scenario}/CMakeLists.txt)
    if(NOT (scenario STREQUAL "physics" OR scenario STREQUAL "conformance") OR BTFORGE_PHYSICS)
      add_subdirectory(${scenario})
    endif()
  endif()
endforeach()
