# Genetic algorithm over behavior trees (docs/ARCHITECTURE.md "GA" sections).
add_library(btforge_ga
  rng.cpp
  config.cpp
  genes.cpp
  random_genome.cpp
  mutation.cpp
  crossover.cpp
  selection.cpp
  distance.cpp
  evaluation.cpp
  checkpoint.cpp
  evolve.cpp
  output.cpp
)
target_link_libraries(btforge_ga PUBLIC btforge_sim btforge_planner btforge_model btforge_bt TBB::tbb nlohmann_json::nlohmann_json
                                 PRIVATE btforge_io)
if(BTFORGE_MPI)
  add_subdirectory(mpi)
endif()

# The headers a consumer includes (cmake/btforge_headers.cmake); the others here are internal.
btforge_public_headers(btforge_ga
  checkpoint.hpp
  config.hpp
  crossover.hpp
  distance.hpp
  evaluation.hpp
  evolve.hpp
  genes.hpp
  mutation.hpp
  output.hpp
  random_genome.hpp
  rng.hpp
  selection.hpp
  state.hpp
)
