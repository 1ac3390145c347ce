# Online replanning (`btforge run --replan`): episodes in which PA-BT re-expands the tree when a
# disturbance takes the world where the tree does not reach. It runs episodes, so it sits above
# both the planner and sim (docs/ARCHITECTURE.md, "The dependency rule").
add_library(btforge_replan
  replan.cpp
)
target_link_libraries(btforge_replan PUBLIC btforge_planner btforge_sim)

# The headers a consumer includes (cmake/btforge_headers.cmake); the others here are internal.
btforge_public_headers(btforge_replan
  replan.hpp
)
