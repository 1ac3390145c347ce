# Code shared by tests and benchmarks (bench/CMakeLists.txt adds it when the tests are off).
add_subdirectory(support)
# One folder per module; each adds its own GoogleTest executables. Physics and MPI tests exist
# only in builds that have those worlds (the sanitizer build has neither physics nor MPI).
foreach(module io bt model sim planner replan physics ga viewer cli mpi)
  if(module STREQUAL "physics" AND NOT TARGET btforge_physics)
    continue()
  endif()
  if(module STREQUAL "mpi" AND NOT TARGET btforge_ga_mpi)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# Hostile inputs end to end: exit codes, messages, and no file changed outside a run's
# outputs.
add_test(NAME hostile_inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs.sh $<TARGET_FILE:btforge>
                                     ${PROJECT_SOURCE_DIR})

# The dependency rule of docs/ARCHITECTURE.md over every C++ file (modules, tests, benchmarks), and
# its self-test: a wrong-way include planted in a temporary copy must fail the check.
add_test(NAME dependency_rule COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dependency_rule.sh ${PROJECT_SOURCE_DIR})
add_test(NAME dependency_rule.self_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dependency_rule.sh --self-test
                                                ${PROJECT_SOURCE_DIR})

# Tables are read by the id, never through a cast at the subscript (docs/ARCHITECTURE.md).
add_test(NAME id_tables_rule COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/id_tables_rule.sh ${PROJECT_SOURCE_DIR})
add_test(NAME id_tables_rule.self_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/id_tables_rule.sh --self-test
                                                ${PROJECT_SOURCE_DIR})

# Every repository path docs/ARCHITECTURE.md cites names a file or folder of the tree, and the
# self-test: planted wrong paths in a copy of the document must fail the check.
add_test(NAME docs_paths COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_paths.sh ${PROJECT_SOURCE_DIR})
add_test(NAME docs_paths.self_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_paths.sh --self-test ${PROJECT_SOURCE_DIR})

# docs/commands.md quotes every command's --help: the quotes must be what the binary prints.
add_test(NAME docs_help COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_help.sh $<TARGET_FILE:btforge>)
