# A project of its own that uses an installed btforge only (README, "Use btforge from C++"):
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
