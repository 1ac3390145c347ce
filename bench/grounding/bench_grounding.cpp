// bench_grounding DOMAIN.pddl PROBLEM.pddl [...]: reading and grounding time per PDDL task
// (best of 3), ground actions and literals, reachable grounding against the full one.
// Figures in bench/RESULTS.md ("Grounding").
#include <chrono>
#include <cstdio>
#include <string>

#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace btforge::model;
  if (argc < 3 || argc % 2 == 0) {
    std::fprintf(stderr, "usage: bench_grounding DOMAIN.pddl PROBLEM.pddl [DOMAIN PROBLEM ...]\n");
    return 2;
  }
  std::printf("%-60s %9s %9s %10s %9s %12s\n", "problem", "read_ms", "ground_ms", "actions", "literals",
              "full_actions");
  for (int i = 1; i + 1 < argc; i += 2) {
    double read_ms = 1e18, ground_ms = 1e18;
    LoadResult loaded;
    GroundResult grounded;
    for (int run = 0; run < 3; ++run) {
      auto t0 = std::chrono::steady_clock::now();
      loaded = load_pddl_files(argv[i], argv[i + 1]);
      read_ms = std::min(read_ms, ms_since(t0));
      if (!loaded.domain) break;
      t0 = std::chrono::steady_clock::now();
      grounded = ground(*loaded.domain);
      ground_ms = std::min(ground_ms, ms_since(t0));
    }
    if (!loaded.domain || !grounded.grounded) {
      const auto& diags = loaded.domain ? grounded.diagnostics : loaded.diagnostics;
      std::printf("%-60s error: %s\n", argv[i + 1], diags.empty() ? "?" : diags.front().str().c_str());
      continue;
    }
    // What every type-correct binding would be (the old grounder's count), without building it.
    unsigned long long full = 0;
    for (const auto& a : loaded.domain->actions) {
      unsigned long long c = 1;
      for (TypeId t : a.param_types) c *= loaded.domain->type(t).objects.size();
      full += c;
    }
    std::printf("%-60s %9.1f %9.1f %10zu %9zu %12llu\n", argv[i + 1], read_ms, ground_ms,
                grounded.grounded->action_count(), grounded.grounded->literal_count(), full);
  }
  return 0;
}
