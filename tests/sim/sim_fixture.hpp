#pragma once
// tower3 for the symbolic-world tests: loaded once per test program and shared (they only read it).
#include "tests/common/domain_fixture.hpp"

namespace btforge::testing {

inline const LoadedTestDomain& tower() {
  static const LoadedTestDomain d("domains/tower3.yaml");
  return d;
}

}  // namespace btforge::testing
