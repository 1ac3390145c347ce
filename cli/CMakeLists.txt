add_executable(btforge
  main.cpp
  common.cpp
  check.cpp
  run.cpp
  show.cpp
  plan.cpp
  planning.cpp
  external_tools.cpp
  worlds.cpp
  ga_flags.cpp
  tree_output.cpp
  evolve.cpp
  compare.cpp
  compare_report.cpp
  convert.cpp
)
target_link_libraries(btforge PRIVATE btforge_ga btforge_planner btforge_sim btforge_model btforge_bt btforge_io CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET btforge_physics)
  target_link_libraries(btforge PRIVATE btforge_physics)
  target_compile_definitions(btforge PRIVATE BTFORGE_HAS_PHYSICS=1)
endif()
if(BTFORGE_MPI)
  target_link_libraries(btforge PRIVATE btforge_ga_mpi)
  target_compile_definitions(btforge PRIVATE BTFORGE_HAS_MPI=1)
endif()
