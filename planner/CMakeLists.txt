# PA-BT planner (issue 3)
add_library(btforge_planner
  agenda.cpp
  analysis.cpp
  cycles.cpp
  expansion.cpp
  goal_order.cpp
  landmarks.cpp
  livelock.cpp
  mutex.cpp
  open_list.cpp
  pabt.cpp
  plan_improve.cpp
  plan_tree.cpp
  reachability.cpp
  relaxed.cpp
  search.cpp
  solve.cpp
)
target_link_libraries(btforge_planner PUBLIC btforge_model btforge_bt Boost::graph)
