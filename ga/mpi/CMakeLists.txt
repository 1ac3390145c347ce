# GA evaluation over MPI (issue 8): only built with -DBTFORGE_MPI=ON.
add_library(btforge_ga_mpi mpi_evaluator.cpp)
target_link_libraries(btforge_ga_mpi PUBLIC btforge_ga btforge_bt MPI::MPI_CXX)
