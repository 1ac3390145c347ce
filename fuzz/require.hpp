#pragma once
// What every target checks with: a broken invariant aborts, so libFuzzer saves the input.
#include <cstdio>
#include <cstdlib>

namespace btforge::fuzz {

// A broken invariant is a finding: abort so libFuzzer saves the input.
inline void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz: invariant broken: %s\n", what);
    std::abort();
  }
}

}  // namespace btforge::fuzz
