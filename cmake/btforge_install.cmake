# btforge as a library: usage requirements, btforge:: aliases, install rules and the
# btforge CMake package. Central so that module CMakeLists.txt files only say what they build:
# every btforge_* library under a module folder is found here, whichever module adds it.
#
#   btforge_<name>  ->  btforge::<name> (build-tree alias and exported name)
#   public headers  ->  <prefix>/include/btforge/<module>/...   (#include <btforge/bt/tree.hpp>)
#   libraries       ->  <prefix>/lib
#   package         ->  <prefix>/lib/cmake/btforge/btforgeConfig.cmake (+ version, targets)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Folders that hold no installed module: the command, tests, benchmarks, fuzzers, examples.
set(BTFORGE_NOT_INSTALLED_DIRS cli tests bench fuzz examples cmake)

# Appends to `out_libs` every btforge_* library defined in `dir` or below, and to `out_dirs`
# the folders that define them.
function(btforge_collect_libraries dir out_libs out_dirs)
  set(libs ${${out_libs}})
  set(dirs ${${out_dirs}})
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(target MATCHES "^btforge_" AND type MATCHES "^(STATIC|SHARED|MODULE|OBJECT|INTERFACE)_LIBRARY$")
      list(APPEND libs ${target})
      list(APPEND dirs ${dir})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    btforge_collect_libraries(${sub} libs dirs)
  endforeach()
  set(${out_libs} ${libs} PARENT_SCOPE)
  set(${out_dirs} ${dirs} PARENT_SCOPE)
endfunction()

set(BTFORGE_LIBRARIES)
set(BTFORGE_LIBRARY_DIRS)
get_property(_btforge_top_dirs DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTY SUBDIRECTORIES)
foreach(dir IN LISTS _btforge_top_dirs)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${dir})
  if(NOT rel IN_LIST BTFORGE_NOT_INSTALLED_DIRS)
    btforge_collect_libraries(${dir} BTFORGE_LIBRARIES BTFORGE_LIBRARY_DIRS)
  endif()
endforeach()
list(REMOVE_DUPLICATES BTFORGE_LIBRARY_DIRS)

foreach(lib IN LISTS BTFORGE_LIBRARIES)
  string(REGEX REPLACE "^btforge_" "" name ${lib})
  # The source root in the build tree, include/ once installed: the same #include lines.
  target_include_directories(${lib} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${name})
  add_library(btforge::${name} ALIAS ${lib})
endforeach()

# Simbody's NDEBUG workaround, on the physics target only and on whatever includes its headers
# (PUBLIC): Debian's Simbody is built with asserts on, and code that includes its headers with
# NDEBUG defined gets another object layout and segfaults in realizeTopology(). -UNDEBUG comes
# after the configuration's flags on the compile line, so it wins over a -DNDEBUG there. In this
# build tree it is added only when the flags define NDEBUG (our default -O2 does not, so the
# compile lines stay those ccache already knows); an installed consumer always gets it, since
# its flags are not known here.
if(TARGET btforge_physics)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _btforge_config)
  get_property(_btforge_defs DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTY COMPILE_DEFINITIONS)
  if(CMAKE_CONFIGURATION_TYPES OR "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_btforge_config}} ${_btforge_defs}" MATCHES "NDEBUG")
    set(_btforge_undef_ndebug -UNDEBUG)
  else()
    set(_btforge_undef_ndebug "")
  endif()
  target_compile_options(btforge_physics PUBLIC
    "$<BUILD_INTERFACE:${_btforge_undef_ndebug}>" "$<INSTALL_INTERFACE:-UNDEBUG>")
endif()

if(NOT BTFORGE_INSTALL)
  return()
endif()

# Headers: each library's public FILE_SET (btforge_public_headers), never a whole folder.
install(TARGETS ${BTFORGE_LIBRARIES} EXPORT btforgeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT btforge_dev
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT btforge_dev
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The command; btforge-full, where built, sits beside btforge, which hands it most commands.
if(TARGET btforge)
  install(TARGETS btforge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
if(TARGET btforge-full)
  install(TARGETS btforge-full RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

set(BTFORGE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/btforge)
install(EXPORT btforgeTargets NAMESPACE btforge:: DESTINATION ${BTFORGE_CMAKE_DIR} COMPONENT btforge_dev)
# What btforgeConfig.cmake must find again (cmake/btforgeConfig.cmake.in).
if(TARGET btforge_physics)
  set(BTFORGE_CONFIG_PHYSICS ON)
else()
  set(BTFORGE_CONFIG_PHYSICS OFF)
endif()
if(TARGET btforge_ga_mpi)
  set(BTFORGE_CONFIG_MPI ON)
else()
  set(BTFORGE_CONFIG_MPI OFF)
endif()
set(BTFORGE_CONFIG_COMPONENTS)
foreach(lib IN LISTS BTFORGE_LIBRARIES)
  string(REGEX REPLACE "^btforge_" "" name ${lib})
  list(APPEND BTFORGE_CONFIG_COMPONENTS ${name})
endforeach()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/btforgeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/btforgeConfig.cmake INSTALL_DESTINATION ${BTFORGE_CMAKE_DIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/btforgeConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/btforgeConfig.cmake ${PROJECT_BINARY_DIR}/btforgeConfigVersion.cmake
        DESTINATION ${BTFORGE_CMAKE_DIR} COMPONENT btforge_dev)

# A broken install fails the tests: install into a scratch prefix, then configure, build and run
# examples/ (a separate project that knows only find_package(btforge)). Not in the sanitizer
# build: the libraries there need the sanitizer runtime, which a plain consumer does not link.
if(BTFORGE_TESTS AND NOT BTFORGE_SANITIZE AND NOT CMAKE_CONFIGURATION_TYPES)
  add_test(NAME Install.ExamplesBuildAndRunAgainstInstall
    COMMAND ${CMAKE_COMMAND}
      -DBTFORGE_BUILD_DIR=${PROJECT_BINARY_DIR}
      -DBTFORGE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DBTFORGE_SCRATCH=${PROJECT_BINARY_DIR}/install-test
      -DBTFORGE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DBTFORGE_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
      -P ${PROJECT_SOURCE_DIR}/cmake/test_install.cmake)
  set_tests_properties(Install.ExamplesBuildAndRunAgainstInstall PROPERTIES LABELS install TIMEOUT 600)
endif()
