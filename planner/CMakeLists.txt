# PA-BT planner (issue 3)
add_library(btforge_planner
  analysis.cpp
  cycles.cpp
  expansion.cpp
  goal_order.cpp
  mutex.cpp
  pabt.cpp
  reachability.cpp
  replan.cpp
)
target_link_libraries(btforge_planner PUBLIC btforge_sim btforge_model btforge_bt Boost::graph)
