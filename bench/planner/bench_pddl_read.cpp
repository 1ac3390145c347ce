// bench_pddl_read DOMAIN.pddl PROBLEM.pddl: the PDDL reader alone (no grounding): wall time,
// peak resident memory before and after, and that peak against the problem file's size.
// Run by bench/planner/pddl_reader_scale.sh; figures in bench/RESULTS.md ("PDDL reader memory").
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>

#include "btforge/model/pddl_reader.hpp"

namespace {

long peak_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // KiB on Linux
}

}  // namespace

int main(int argc, char** argv) {
  using namespace btforge::model;
  if (argc != 3) {
    std::fprintf(stderr, "usage: bench_pddl_read DOMAIN.pddl PROBLEM.pddl\n");
    return 2;
  }
  std::ifstream problem(argv[2], std::ios::binary | std::ios::ate);
  const double bytes = static_cast<double>(problem.tellg());
  const long before = peak_kb();
  const auto t0 = std::chrono::steady_clock::now();
  const LoadResult r = load_pddl_files(argv[1], argv[2]);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const long after = peak_kb();
  std::printf(
      "%s: %.0f bytes, %s, %zu init atoms, %zu diagnostics; read %.2f s, peak %ld KB (%ld before), "
      "%.1fx the file\n",
      argv[2], bytes, r.domain ? "valid" : "invalid", r.domain ? r.domain->init.size() : 0, r.diagnostics.size(), s,
      after, before, after * 1024.0 / bytes);
  return 0;
}
