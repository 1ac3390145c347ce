# cmake -P script behind the CTest test Install.ExamplesBuildAndRunAgainstInstall
# (cmake/btforge_install.cmake): installs the build tree into a scratch prefix, then configures,
# builds and runs examples/ against that prefix only. Any step failing fails the test.
foreach(var BTFORGE_BUILD_DIR BTFORGE_SOURCE_DIR BTFORGE_SCRATCH BTFORGE_CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "test_install.cmake: -D${var}=... is required")
  endif()
endforeach()

set(prefix ${BTFORGE_SCRATCH}/prefix)
set(examples_build ${BTFORGE_SCRATCH}/examples-build)
file(REMOVE_RECURSE ${BTFORGE_SCRATCH})

function(step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${name}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("install" ${CMAKE_COMMAND} --install ${BTFORGE_BUILD_DIR} --prefix ${prefix})
foreach(header bt/tree.hpp bt/world.hpp model/domain.hpp model/strips_world.hpp planner/solve.hpp replan/replan.hpp)
  if(NOT EXISTS ${prefix}/include/btforge/${header})
    message(FATAL_ERROR "install: ${prefix}/include/btforge/${header} is missing")
  endif()
endforeach()
# The readers' private headers (cmake/btforge_install.cmake, BTFORGE_PRIVATE_HEADER_DIRS).
foreach(private model/yaml_reader model/pddl_reader model/grounder)
  if(EXISTS ${prefix}/include/btforge/${private})
    message(FATAL_ERROR "install: private headers installed under ${prefix}/include/btforge/${private}")
  endif()
endforeach()

# Release with CMake's own flags (-O3 -DNDEBUG): what a consumer typically builds with.
set(configure ${CMAKE_COMMAND} -S ${BTFORGE_SOURCE_DIR}/examples -B ${examples_build}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${BTFORGE_CXX_COMPILER})
if(BTFORGE_LAUNCHER)
  list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${BTFORGE_LAUNCHER})
endif()
step("configure examples" ${configure})
step("build examples" ${CMAKE_COMMAND} --build ${examples_build} -j2)

set(domain ${BTFORGE_SOURCE_DIR}/domains/tower3.yaml)
step("plan_and_export" ${examples_build}/plan_and_export ${domain} ${BTFORGE_SCRATCH}/tower3.xml)
if(NOT step_output MATCHES "Sequence" OR NOT EXISTS ${BTFORGE_SCRATCH}/tower3.xml)
  message(FATAL_ERROR "plan_and_export: no tree printed or no XML written:\n${step_output}")
endif()
file(READ ${BTFORGE_SCRATCH}/tower3.xml xml)
if(NOT xml MATCHES "<root" OR NOT xml MATCHES "BehaviorTree")
  message(FATAL_ERROR "plan_and_export: ${BTFORGE_SCRATCH}/tower3.xml is not BT.CPP XML:\n${xml}")
endif()
step("tick_custom_world" ${examples_build}/tick_custom_world ${domain})
if(NOT step_output MATCHES "SUCCESS")
  message(FATAL_ERROR "tick_custom_world: the tree did not reach SUCCESS:\n${step_output}")
endif()
message(STATUS "examples built and ran against ${prefix}")
