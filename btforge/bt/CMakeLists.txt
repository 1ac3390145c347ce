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

# The headers a consumer includes (cmake/btforge_headers.cmake); the others here are internal.
btforge_public_headers(btforge_bt
  dot.hpp
  executor.hpp
  genome.hpp
  ids.hpp
  json.hpp
  status.hpp
  text_view.hpp
  trace.hpp
  trace_reader.hpp
  tree.hpp
  tree_file.hpp
  tree_parse.hpp
  vocabulary.hpp
  world.hpp
  xml.hpp
)
