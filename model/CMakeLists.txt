add_library(btforge_model
  diagnostic.cpp
  domain.cpp
  names.cpp
  pddl_lexer.cpp
  pddl_reader.cpp
  yaml_writer.cpp
  grounding.cpp
  state.cpp
  strips_world.cpp
  literal_syntax.cpp
  yaml_location.cpp
  yaml_section.cpp
)
target_link_libraries(btforge_model PUBLIC btforge_bt yaml-cpp PRIVATE btforge_io)
