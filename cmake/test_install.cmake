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
# Only the public headers are installed: a few the examples need must be there, internals must not
# (the planner's expansion and ticker, the readers' folders, the physics world's Simbody side), and
# no installed header includes Simbody.
foreach(header btforge/bt/tree.hpp btforge/bt/world.hpp btforge/model/domain.hpp btforge/model/strips_world.hpp btforge/planner/solve.hpp
               btforge/replan/replan.hpp)
  if(NOT EXISTS ${prefix}/include/${header})
    message(FATAL_ERROR "install: ${prefix}/include/${header} is missing")
  endif()
endforeach()
foreach(internal btforge/model/yaml_reader btforge/model/pddl_reader btforge/model/grounder btforge/planner/pabt/expansion.hpp
                 btforge/planner/pabt/ticker.hpp btforge/sim/physics/physics_world_impl.hpp btforge/sim/physics/stepper.hpp)
  if(EXISTS ${prefix}/include/${internal})
    message(FATAL_ERROR "install: internal ${prefix}/include/${internal} was installed")
  endif()
endforeach()
file(GLOB_RECURSE installed_headers ${prefix}/include/*.hpp)
foreach(header IN LISTS installed_headers)
  file(STRINGS ${header} simbody REGEX "#include <(Simbody|SimTK)")
  if(simbody)
    message(FATAL_ERROR "install: ${header} includes Simbody: ${simbody}")
  endif()
endforeach()

# Release with CMake's own flags (-O3 -DNDEBUG): what a consumer typically builds with.
set(configure ${CMAKE_COMMAND} -S ${BTFORGE_SOURCE_DIR}/examples -B ${examples_build}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${BTFORGE_CXX_COMPILER}
    -DBTFORGE_EVERY_HEADER=ON)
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
