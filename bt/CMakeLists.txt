add_library(btforge_bt
  tree.cpp
  vocabulary.cpp
  executor.cpp
  genome.cpp
)
target_link_libraries(btforge_bt PUBLIC nlohmann_json::nlohmann_json PRIVATE tinyxml2::tinyxml2)
