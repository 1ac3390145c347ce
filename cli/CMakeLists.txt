# The command line: btforge_cli (every subcommand, linked by the tests and by btforge-full) and
# the executables (cli/full_binary.hpp, docs/ARCHITECTURE.md "Two executables"):
#   btforge-full  every command and world: Simbody and Open MPI when built.
#   btforge       the lean front: `plan` to text, genome, json or dot, linked without Simbody,
#                 Open MPI, TBB and tinyxml2 (statically where Debian ships the archives); every
#                 other command is handed to btforge-full beside it.
# A build without Simbody and MPI has nothing to leave out: btforge is then the whole command.
add_library(btforge_cli STATIC
  common.cpp
  tree_input.cpp
  check.cpp
  run.cpp
  show.cpp
  plan.cpp
  planning.cpp
  external_tools.cpp
  worlds.cpp
  ga_flags.cpp
  tree_output.cpp
  flag_checks.cpp
  full_binary.cpp
  evolve.cpp
  compare.cpp
  compare_report.cpp
  progress.cpp
  text_escape.cpp
  convert.cpp
  json_errors.cpp
)
target_include_directories(btforge_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btforge_cli PUBLIC btforge_viewer btforge_ga btforge_replan btforge_planner btforge_sim btforge_model btforge_bt
                                         btforge_io CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET btforge_physics)
  target_link_libraries(btforge_cli PUBLIC btforge_physics)
  target_compile_definitions(btforge_cli PUBLIC BTFORGE_HAS_PHYSICS=1)
endif()
if(BTFORGE_MPI)
  target_link_libraries(btforge_cli PUBLIC btforge_ga_mpi)
  target_compile_definitions(btforge_cli PUBLIC BTFORGE_HAS_MPI=1)
endif()

if(NOT TARGET btforge_physics AND NOT BTFORGE_MPI)
  add_executable(btforge main.cpp)
  target_link_libraries(btforge PRIVATE btforge_cli)
  return()
endif()

add_executable(btforge-full main.cpp)
target_link_libraries(btforge-full PRIVATE btforge_cli)

# The lean front compiles its few sources itself (BTFORGE_LEAN: no XML, png, svg or html code
# paths) and links the module archives by file, so none of their other dependencies (TBB,
# tinyxml2, Simbody, MPI) comes along. btforge/bt/tree_file.cpp is compiled here too: the archive's copy
# would pull in the XML reader.
add_executable(btforge main.cpp plan.cpp planning.cpp common.cpp tree_output.cpp flag_checks.cpp full_binary.cpp text_escape.cpp
                       json_errors.cpp
                       ${PROJECT_SOURCE_DIR}/btforge/bt/tree_file.cpp)
target_compile_definitions(btforge PRIVATE BTFORGE_LEAN=1)
target_include_directories(btforge PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(btforge PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
add_dependencies(btforge btforge-full btforge_planner btforge_sim btforge_model btforge_bt btforge_io)
# Static archives of yaml-cpp and Boost.Graph where the system has them (Debian does); a fully
# static executable then loads no shared library at all (bench/RESULTS.md, "Start-up").
find_library(BTFORGE_YAML_CPP_ARCHIVE NAMES libyaml-cpp.a)
find_library(BTFORGE_BOOST_GRAPH_ARCHIVE NAMES libboost_graph.a)
if(BTFORGE_YAML_CPP_ARCHIVE AND BTFORGE_BOOST_GRAPH_ARCHIVE AND NOT BTFORGE_SANITIZE)
  set(_lean_system ${BTFORGE_YAML_CPP_ARCHIVE} ${BTFORGE_BOOST_GRAPH_ARCHIVE})
  # One loadable segment for code and data instead of page-aligned separate ones: fewer pages
  # to fault in at start, about 10% of the front's start-up (bench/RESULTS.md, "Start-up").
  target_link_options(btforge PRIVATE -static -Wl,-z,noseparate-code)
else()
  set(_lean_system yaml-cpp Boost::graph)
endif()
# Of btforge_sim only the physics: section's reader is linked (cli/common.hpp scene_reads): plan
# refuses a domain whose section check refuses, as every other command does.
target_link_libraries(btforge PRIVATE
  $<TARGET_FILE:btforge_planner> $<TARGET_FILE:btforge_sim> $<TARGET_FILE:btforge_model>
  $<TARGET_FILE:btforge_bt> $<TARGET_FILE:btforge_io> ${_lean_system} Threads::Threads)
