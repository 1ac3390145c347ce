add_library(btforge_sim
  episode.cpp
  episode_batch.cpp
  episode_pool.cpp
  symbolic_world.cpp
)
target_link_libraries(btforge_sim PUBLIC btforge_model btforge_bt Boost::headers PRIVATE TBB::tbb)

if(BTFORGE_PHYSICS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/physics/CMakeLists.txt)
  add_subdirectory(physics)
endif()

# The headers a consumer includes (cmake/btforge_headers.cmake); the others here are internal.
btforge_public_headers(btforge_sim
  episode.hpp
  episode_batch.hpp
  episode_pool.hpp
  seed.hpp
  symbolic_world.hpp
)
