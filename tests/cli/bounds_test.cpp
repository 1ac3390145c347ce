// Resource bounds (issue 7): a domain whose grounding would exceed --max-ground (default 10
// million ground actions) stops with a clear file:line:col error before anything is allocated
// for it, and --max-ground sets the limit.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <string>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::run_cli;

// A domain with `objects` things and one action over `params` of them: objects^params bindings.
std::string write_domain(const std::string& name, int objects, int params) {
  const std::string path = ::testing::TempDir() + name + "_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream out(path);
  out << "domain: " << name << "\ntypes:\n  thing: [";
  for (int i = 0; i < objects; ++i) out << (i ? ", " : "") << "o" << i;
  out << "]\npredicates:\n  mark: [thing]\n  done: []\nactions:\n  combine:\n    params: {";
  for (int p = 0; p < params; ++p) out << (p ? ", " : "") << "x" << p << ": thing";
  out << "}\n    pre: [mark(x0)]\n    add: [done]\n    del: []\ninit: [mark(o0)]\ngoal: [done]\n";
  return path;
}

// Peak resident set of any child this process has waited for, in MiB (Linux: ru_maxrss in KiB).
long children_peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return usage.ru_maxrss / 1024;
}

TEST(CliBounds, DefaultLimitStopsTwentyMillionGroundActionsBeforeAllocating) {
  // 4500^2 = 20,250,000 ground actions: twice the default limit. Grounding them would take
  // gigabytes (each GroundAction holds a name and three literal lists).
  const std::string path = write_domain("twenty_million", 4500, 2);
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_cli("check " + path);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  // The error names the action template's location and both numbers.
  EXPECT_NE(r.err.find(path + ":8:3: error: grounding would create 20250000 ground actions, "
                              "more than the limit 10000000 (--max-ground)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
  std::cout << "peak RSS of btforge check: " << children_peak_rss_mib() << " MiB in " << seconds << " s\n";
  EXPECT_LT(children_peak_rss_mib(), 300) << "the limit must be checked before grounding allocates";
  EXPECT_LT(seconds, 30.0);
}

TEST(CliBounds, AstronomicalCountsAreReportedWithoutOverflow) {
  // 1000^6 = 10^18 fits in 64 bits; 1000^7 does not and is reported as saturated.
  const std::string six = write_domain("exa", 1000, 6);
  const auto r6 = run_cli("check " + six);
  EXPECT_EQ(r6.exit_code, 2);
  EXPECT_NE(r6.err.find("grounding would create 1000000000000000000 ground actions"), std::string::npos) << r6.err;

  const std::string seven = write_domain("zetta", 1000, 7);
  const auto r7 = run_cli("check " + seven);
  EXPECT_EQ(r7.exit_code, 2);
  EXPECT_NE(r7.err.find("grounding would create more than 18446744073709551615 ground actions"), std::string::npos)
      << r7.err;
  EXPECT_LT(children_peak_rss_mib(), 300);
}

TEST(CliBounds, MaxGroundSetsTheLimit) {
  // 40^2 = 1600 ground actions.
  const std::string path = write_domain("sixteen_hundred", 40, 2);
  const auto ok = run_cli("check " + path + " --json");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"ground_actions\": 1560"), std::string::npos) << ok.out;  // distinct objects only

  const auto low = run_cli("check " + path + " --max-ground 1599");
  EXPECT_EQ(low.exit_code, 2);
  EXPECT_NE(low.err.find("grounding would create 1600 ground actions, more than the limit 1599 (--max-ground)"),
            std::string::npos)
      << low.err;
  EXPECT_EQ(run_cli("check " + path + " --max-ground 1600").exit_code, 0);
}

TEST(CliBounds, GroundLiteralsAreBoundedToo) {
  // One action with one binding, but a 5-ary predicate over 100 objects: 10^10 + 1 literals.
  const std::string path = ::testing::TempDir() + "wide_predicate_" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream out(path);
    out << "domain: wide\ntypes:\n  thing: [";
    for (int i = 0; i < 100; ++i) out << (i ? ", " : "") << "o" << i;
    out << "]\npredicates:\n  link: [thing, thing, thing, thing, thing]\n  done: []\n"
           "actions:\n  finish:\n    params: {}\n    pre: []\n    add: [done]\n    del: []\n"
           "init: []\ngoal: [done]\n";
  }
  const auto r = run_cli("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path + ":5:3: error: grounding would create 10000000001 ground literals"), std::string::npos)
      << r.err;
}

TEST(CliBounds, NonsenseLimitIsAUsageError) {
  EXPECT_EQ(run_cli("check domains/tower3.yaml --max-ground many").exit_code, 2);
  // CLI11 would wrap -5 to 2^64 - 5 (no limit at all): the option takes positive numbers only.
  EXPECT_EQ(run_cli("check domains/tower3.yaml --max-ground -5").exit_code, 2);
  EXPECT_EQ(run_cli("run domains/tower3.yaml --max-ground 0").exit_code, 2);
}

}  // namespace
}  // namespace btforge
