# The scene of a domain's physics: section (scene_config.hpp and the files it reads with) and
# the gripper's motions are Simbody-free and live here: the symbolic world derives the durations
# of the skills' actions from them (skill_timing.hpp), and the physics world moves by them.
add_library(btforge_sim
  episode.cpp
  episode_batch.cpp
  episode_pool.cpp
  symbolic_world.cpp
  scene_config.cpp
  scene_sections.cpp
  start_layout.cpp
  world_agreement.cpp
  gripper_motion.cpp
  skill_timing.cpp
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
  scene_config.hpp
  gripper_motion.hpp
  skill_timing.hpp
)
