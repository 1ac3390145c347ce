# libFuzzer targets: `make fuzz` configures build-fuzz with clang++-14 and runs them.
# The whole build is compiled with -fsanitize=fuzzer-no-link (CMAKE_CXX_FLAGS, set by the
# Makefile) so the libraries carry coverage instrumentation; only these targets link libFuzzer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "BTFORGE_FUZZ needs clang (libFuzzer); fuzz targets are not built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

# Each target links the module of the reader it fuzzes (and what that links).
set(fuzz_libraries_fuzz_trace btforge_bt)
set(fuzz_libraries_fuzz_checkpoint btforge_ga)
foreach(target fuzz_domain fuzz_genome fuzz_xml fuzz_json fuzz_pddl fuzz_trace fuzz_checkpoint)
  add_executable(${target} ${target}.cpp)
  if(DEFINED fuzz_libraries_${target})
    target_link_libraries(${target} PRIVATE ${fuzz_libraries_${target}})
  else()
    target_link_libraries(${target} PRIVATE btforge_model btforge_bt)
  endif()
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${target} PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
