add_library(btforge_model
  diagnostic.cpp
  domain.cpp
  grounding.cpp
)
target_link_libraries(btforge_model PUBLIC btforge_bt yaml-cpp PRIVATE btforge_io)
