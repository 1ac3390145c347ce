# Code shared by tests and benchmarks (bench/CMakeLists.txt adds it when the tests are off).
add_subdirectory(support)
# A test program of whole commands (tests/cli, tests/viewer): it runs the btforge binary, built
# first, on files of the source tree, knows whether the physics world is built, and its tests are
# named after its folder. SLOW labels them slow (the sanitizer run leaves them out).
#   btforge_command_test(NAME SOURCE... [LIBS LIBRARY...] [SLOW])
function(btforge_command_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SLOW" "" "LIBS")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             BTFORGE_BINARY="$<TARGET_FILE:btforge>")
  add_dependencies(${name} btforge)
  if(TARGET btforge_physics)
    target_compile_definitions(${name} PRIVATE BTFORGE_HAS_PHYSICS=1)
  endif()
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  if(arg_SLOW)
    gtest_discover_tests(${name} TEST_PREFIX "${folder}." PROPERTIES LABELS slow TIMEOUT 600)
  else()
    gtest_discover_tests(${name} TEST_PREFIX "${folder}.")
  endif()
endfunction()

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
