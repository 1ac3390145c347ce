cmake_minimum_required(VERSION 3.23)  # FILE_SET HEADERS (cmake/btforge_headers.cmake)
# Before project(): whether whoever configures gave release flags of their own (see below).
if(DEFINED CACHE{CMAKE_CXX_FLAGS_RELEASE})
  set(BTFORGE_RELEASE_FLAGS_GIVEN TRUE)
endif()
project(btforge VERSION 0.1.0 LANGUAGES CXX)
# btforge included by another project (add_subdirectory, FetchContent): its cache and its build
# type are the includer's, and tests and benchmarks are off unless asked for.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(BTFORGE_TOP_LEVEL ON)
else()
  set(BTFORGE_TOP_LEVEL OFF)
endif()

# C++17, not C++20: Simbody 3.7's headers break under C++20's rewritten comparisons.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(BTFORGE_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Debian's Simbody is built with asserts on, and client code compiled with NDEBUG segfaults in
# realizeTopology() (layout mismatch). The physics target and everything that includes its
# headers are compiled with -UNDEBUG whatever the flags (cmake/btforge_install.cmake). Our own
# default stays -O2 without NDEBUG for every module, so asserts stay live everywhere and the
# figures of bench/RESULTS.md stay comparable;
# set once on the first configure, so -DCMAKE_CXX_FLAGS_RELEASE=... is honoured.
if(BTFORGE_TOP_LEVEL AND NOT BTFORGE_RELEASE_FLAGS_GIVEN)
  set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "" FORCE)
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g" CACHE STRING "" FORCE)
endif()

option(BTFORGE_WERROR "Treat warnings as errors" OFF)
option(BTFORGE_TESTS "Build the tests" ${BTFORGE_TOP_LEVEL})
option(BTFORGE_BENCH "Build the benchmarks" ${BTFORGE_TOP_LEVEL})
option(BTFORGE_INSTALL "Generate the install rules and the btforge CMake package" ON)
option(BTFORGE_PHYSICS "Build the Simbody physics world" ON)
option(BTFORGE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BTFORGE_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# Tables indexed by ids check every id in Debug builds, the sanitizer suite's (btforge/bt/ids.hpp).
add_compile_definitions($<$<CONFIG:Debug>:BTFORGE_CHECKED_IDS>)
if(BTFORGE_WERROR)
  add_compile_options(-Werror)
endif()
if(BTFORGE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Boost 1.71 REQUIRED COMPONENTS graph)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
if(BTFORGE_PHYSICS)
  find_package(Simbody REQUIRED)
endif()
# GA evaluation over MPI: on by default when Open MPI is found.
set(MPI_DETERMINE_LIBRARY_VERSION TRUE)  # fills MPI_CXX_LIBRARY_VERSION_STRING
find_package(MPI QUIET COMPONENTS CXX)
if(MPI_CXX_FOUND AND MPI_CXX_LIBRARY_VERSION_STRING MATCHES "Open MPI")
  set(BTFORGE_MPI_DEFAULT ON)
else()
  set(BTFORGE_MPI_DEFAULT OFF)
endif()
option(BTFORGE_MPI "Distribute GA evaluation over MPI ranks (btforge evolve --mpi)" ${BTFORGE_MPI_DEFAULT})
if(BTFORGE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# No global include of the source root: every module library carries it as a usage requirement
# (cmake/btforge_install.cmake), so code in this tree and consumers of the installed package write
# the same #include <btforge/planner/solve.hpp>. A module lists the headers it installs
# (btforge_public_headers, cmake/btforge_headers.cmake); the rest are its own.
include(cmake/btforge_headers.cmake)
add_subdirectory(btforge)
add_subdirectory(cli)
# tests/, bench/ and fuzz/ include their own helpers and some compile cli/ sources without
# linking a module library: the source root for those folders only, never a usage requirement.
include_directories(${PROJECT_SOURCE_DIR})
if(BTFORGE_FUZZ)
  add_subdirectory(fuzz)
endif()

if(BTFORGE_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(BTFORGE_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Include directories, btforge:: aliases, install rules, the CMake package and the test that
# builds examples/ against an install (after the tests block: it adds a test).
include(cmake/btforge_install.cmake)
