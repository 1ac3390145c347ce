add_library(btforge_sim
  episode.cpp
  symbolic_world.cpp
)
target_link_libraries(btforge_sim PUBLIC btforge_model btforge_bt Boost::headers)

if(BTFORGE_PHYSICS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/physics/CMakeLists.txt)
  add_subdirectory(physics)
endif()

# The headers a consumer includes (cmake/btforge_headers.cmake); the others here are internal.
btforge_public_headers(btforge_sim
  episode.hpp
  seed.hpp
  symbolic_world.hpp
)
