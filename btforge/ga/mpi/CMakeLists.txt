# GA evaluation over MPI: only built with -DBTFORGE_MPI=ON. wire.cpp is the messages
# (no MPI calls, tested without mpirun), mpi_evaluator.cpp rank 0's scheduler, worker.cpp the
# other ranks' loop.
add_library(btforge_ga_mpi wire.cpp mpi_evaluator.cpp worker.cpp)
target_link_libraries(btforge_ga_mpi PUBLIC btforge_ga btforge_bt MPI::MPI_CXX)

# The headers a consumer includes (cmake/btforge_headers.cmake); the others here are internal.
btforge_public_headers(btforge_ga_mpi
  mpi_evaluator.hpp
)
