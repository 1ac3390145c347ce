add_executable(btforge
  main.cpp
)
target_link_libraries(btforge PRIVATE btforge_sim btforge_model btforge_bt CLI11::CLI11 nlohmann_json::nlohmann_json)
