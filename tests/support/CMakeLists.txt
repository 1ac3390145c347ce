# Code shared by the tests and the benchmarks (instance generators, reference solvers), so that
# bench/ includes no test folder and tests/ no benchmark (tests/dependency_rule.sh checks both).
add_library(btforge_test_support INTERFACE)
target_include_directories(btforge_test_support INTERFACE ${PROJECT_SOURCE_DIR})
