# The Simbody physics world. Only this folder includes Simbody headers (as SYSTEM, so their
# warnings do not break -Werror builds). Never compile it with -DNDEBUG: Debian's Simbody is
# built with asserts on and client code built with NDEBUG segfaults in realizeTopology()
# (layout mismatch); cmake/btforge_install.cmake adds -UNDEBUG to this target and its users.
add_library(btforge_physics
  box_contact.cpp
  gripper.cpp
  scene.cpp
  predicates.cpp
  skills.cpp
  stepper.cpp
  binding.cpp
  goal_poses.cpp
  crawl_guard.cpp
  disturbances.cpp
  integration.cpp
  skill_host.cpp
  sleeping.cpp
  fast_forward.cpp
  physics_world.cpp
)
target_include_directories(btforge_physics SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_link_libraries(btforge_physics PUBLIC btforge_sim ${Simbody_LIBRARIES})

# The headers a consumer includes (cmake/btforge_headers.cmake); the others here are internal.
btforge_public_headers(btforge_physics
  physics_world.hpp
)
