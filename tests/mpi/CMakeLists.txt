# btforge evolve --mpi under mpirun against the single-process run. Only with BTFORGE_MPI.
if(BTFORGE_MPI)
  # The messages alone, without mpirun.
  add_executable(test_mpi_wire wire_test.cpp)
  target_link_libraries(test_mpi_wire PRIVATE btforge_ga_mpi GTest::gtest_main)
  target_compile_definitions(test_mpi_wire PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_mpi_wire TEST_PREFIX "mpi.")
  add_executable(test_mpi mpi_test.cpp)
  target_link_libraries(test_mpi PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(test_mpi PRIVATE BTFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              BTFORGE_BINARY="$<TARGET_FILE:btforge>"
                                              BTFORGE_MPIRUN="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_mpi btforge)
  gtest_discover_tests(test_mpi TEST_PREFIX "mpi." PROPERTIES LABELS mpi TIMEOUT 60)
endif()
