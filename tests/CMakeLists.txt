# One folder per module; each adds its own GoogleTest executables.
foreach(module bt model sim planner physics ga cli mpi)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
