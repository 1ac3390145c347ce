# One folder per module; each adds its own GoogleTest executables. Physics and MPI tests exist
# only in builds that have those worlds (the sanitizer build has neither physics nor MPI).
foreach(module io bt model sim planner physics ga viewer cli mpi)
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
