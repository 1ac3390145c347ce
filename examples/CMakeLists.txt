# A project of its own that uses an installed btforge only (docs/user-guide.md, "Use btforge from C++"):
#   cmake --install build --prefix /opt/btforge
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/opt/btforge
#   cmake --build build-examples
# `make test` does the same into a scratch prefix (cmake/test_install.cmake).
cmake_minimum_required(VERSION 3.16)
project(btforge_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(btforge 0.1 REQUIRED)

add_executable(plan_and_export plan_and_export.cpp)
target_link_libraries(plan_and_export PRIVATE btforge::planner)

add_executable(tick_custom_world tick_custom_world.cpp)
target_link_libraries(tick_custom_world PRIVATE btforge::planner)

# Each installed header compiled alone, as a consumer's first #include of it would be
# (cmake/test_install.cmake turns this on): a public header that needs an uninstalled one fails,
# and the program links every exported library, so a broken link interface fails too.
option(BTFORGE_EVERY_HEADER "Compile every installed btforge header on its own" OFF)
if(BTFORGE_EVERY_HEADER)
  get_target_property(include_dirs btforge::bt INTERFACE_INCLUDE_DIRECTORIES)
  list(GET include_dirs 0 include_dir)
  file(GLOB_RECURSE headers RELATIVE ${include_dir} ${include_dir}/btforge/*.hpp)
  set(sources ${CMAKE_CURRENT_BINARY_DIR}/every_header_sources/main.cpp)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/every_header_sources/main.cpp "int main() { return 0; }\n")
  foreach(header IN LISTS headers)
    string(MAKE_C_IDENTIFIER ${header} name)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/every_header_sources/${name}.cpp)
    file(WRITE ${source} "#include <${header}>\n")
    list(APPEND sources ${source})
  endforeach()
  add_executable(every_header ${sources})
  target_link_libraries(every_header PRIVATE btforge::planner btforge::replan btforge::ga btforge::viewer)
  foreach(optional physics ga_mpi)
    if(TARGET btforge::${optional})
      target_link_libraries(every_header PRIVATE btforge::${optional})
    endif()
  endforeach()
endif()
