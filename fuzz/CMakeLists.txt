# libFuzzer targets (issue 7): `make fuzz` configures build-fuzz with clang++-14 and runs them.
# The whole build is compiled with -fsanitize=fuzzer-no-link (CMAKE_CXX_FLAGS, set by the
# Makefile) so the libraries carry coverage instrumentation; only these targets link libFuzzer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "BTFORGE_FUZZ needs clang (libFuzzer); fuzz targets are not built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

foreach(target fuzz_domain fuzz_genome fuzz_xml fuzz_json)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE btforge_model btforge_bt)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${target} PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
