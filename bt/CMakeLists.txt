add_library(btforge_bt
  tree.cpp
  vocabulary.cpp
  executor.cpp
  genome.cpp
  tree_parse.cpp
  xml.cpp
  json.cpp
  dot.cpp
  text_view.cpp
  tree_file.cpp
  trace.cpp
  trace_reader.cpp
)
target_link_libraries(btforge_bt PUBLIC nlohmann_json::nlohmann_json PRIVATE btforge_io tinyxml2::tinyxml2)
