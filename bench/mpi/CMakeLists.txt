# MPI scenario benchmark: `cmake --build BUILD --target bench_mpi` runs the script.
if(BTFORGE_MPI AND BTFORGE_PHYSICS)
  add_custom_target(bench_mpi
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_mpi.sh $<TARGET_FILE:btforge>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDS btforge
    USES_TERMINAL)
endif()
