# The episode viewer (btforge run --record FILE.html, show --format html): recording through a
# pass-through world, and the self-contained HTML page. Sits between cli and btforge/sim/physics.
set(VIEWER_PAGE_FILES page/viewer.css page/viewer.js page/scene3d.js)
foreach(asset IN LISTS VIEWER_PAGE_FILES)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${asset})
endforeach()
file(READ page/viewer.css VIEWER_CSS)
file(READ page/viewer.js VIEWER_JS)
file(READ page/scene3d.js SCENE3D_JS)
foreach(text VIEWER_CSS VIEWER_JS SCENE3D_JS)
  string(FIND "${${text}}" ")btforge_asset\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "btforge/viewer/page: ${text} contains the raw-string delimiter )btforge_asset\"")
  endif()
endforeach()
configure_file(page_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp @ONLY)

add_library(btforge_viewer
  recording.cpp
  recorder.cpp
  record.cpp
  page.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp
)
target_link_libraries(btforge_viewer PUBLIC btforge_sim btforge_bt btforge_io nlohmann_json::nlohmann_json)
if(TARGET btforge_physics)
  target_sources(btforge_viewer PRIVATE physics_probe.cpp)
  target_link_libraries(btforge_viewer PUBLIC btforge_physics)
else()
  target_sources(btforge_viewer PRIVATE no_physics_probe.cpp)
endif()

# The headers a consumer includes (cmake/btforge_headers.cmake); the others here are internal.
btforge_public_headers(btforge_viewer
  page.hpp
  record.hpp
  recorder.hpp
  recording.hpp
)
