// Resource bounds: a domain whose reachable grounding exceeds --max-ground (default
// model::GroundLimits::kDefaultMaxGroundActions) stops with a clear file:line:col error while its
// memory is still bounded by the limit, and --max-ground sets the limit.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::run_cli;

// A domain with `objects` things, every one marked in init, and one action over `params` of them
// that needs a mark: every distinct binding is reachable.
std::string write_domain(const std::string& name, int objects, int params) {
  const std::string path = ::testing::TempDir() + name + "_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream out(path);
  out << "domain: " << name << "\ntypes:\n  thing: [";
  for (int i = 0; i < objects; ++i) out << (i ? ", " : "") << "o" << i;
  out << "]\npredicates:\n  mark: [thing]\n  done: []\nactions:\n  combine:\n    params: {";
  for (int p = 0; p < params; ++p) out << (p ? ", " : "") << "x" << p << ": thing";
  out << "}\n    pre: [mark(x0)]\n    add: [done]\n    del: []\ninit: [";
  for (int i = 0; i < objects; ++i) out << (i ? ", " : "") << "mark(o" << i << ")";
  out << "]\ngoal: [done]\n";
  return path;
}

// Peak resident set of any child this process has waited for, in MiB (Linux: ru_maxrss in KiB).
long children_peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return usage.ru_maxrss / 1024;
}

TEST(CliBounds, DefaultLimitStopsTwentyMillionReachableGroundActionsWithBoundedMemory) {
  // 4500 * 4499 = 20,245,500 reachable ground actions: twenty times the default limit. Grounding
  // them all would take gigabytes (each GroundAction holds a name and three literal lists).
  const std::string path = write_domain("twenty_million", 4500, 2);
  const auto r = run_cli("check " + path);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  // The error names the action template's location and the limit.
  EXPECT_NE(r.err.find(path + ":8:3: error: grounding reached more than 1000000 ground actions, the limit "
                              "(--max-ground)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
  std::cout << "peak RSS of btforge check: " << children_peak_rss_mib() << " MiB\n";
  EXPECT_LT(children_peak_rss_mib(), 1000) << "grounding must stop at the limit, not build the whole task";
}

TEST(CliBounds, AstronomicalBindingCountsStopAtTheLimitWithoutOverflow) {
  // 1000^6 = 10^18 bindings fits in 64 bits; 1000^7 does not. Both stop at the limit.
  for (int params : {6, 7}) {
    const std::string path = write_domain("huge" + std::to_string(params), 1000, params);
    const auto r = run_cli("check " + path + " --max-ground 100000");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("grounding reached more than 100000 ground actions, the limit (--max-ground)"),
              std::string::npos)
        << r.err;
  }
  EXPECT_LT(children_peak_rss_mib(), 1000);
}

TEST(CliBounds, MaxGroundSetsTheLimit) {
  // 40 * 39 = 1560 reachable ground actions (parameters bind distinct objects).
  const std::string path = write_domain("sixteen_hundred", 40, 2);
  const auto ok = run_cli("check " + path + " --json");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"ground_actions\": 1560"), std::string::npos) << ok.out;

  const auto low = run_cli("check " + path + " --max-ground 1559");
  EXPECT_EQ(low.exit_code, 2);
  EXPECT_NE(low.err.find("grounding reached more than 1559 ground actions, the limit (--max-ground)"),
            std::string::npos)
      << low.err;
  EXPECT_EQ(run_cli("check " + path + " --max-ground 1560").exit_code, 0);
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

// One bound for an action's cost in YAML and PDDL: what convert writes, btforge reads back, and a
// value past the bound is refused with the range in the message.
TEST(CliBounds, ActionCostsHaveOneBoundInYamlAndPddl) {
  const std::string dir = ::testing::TempDir() + "cost_bound_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/d.pddl") << "(define (domain cc) (:requirements :strips :action-costs)\n"
                                    "  (:predicates (a) (b)) (:functions (total-cost))\n"
                                    "  (:action go :parameters () :precondition (a)\n"
                                    "    :effect (and (b) (increase (total-cost) 1000000000))))\n";
  std::ofstream(dir + "/p.pddl") << "(define (problem p) (:domain cc) (:init (a) (= (total-cost) 0)) (:goal (b))\n"
                                    "  (:metric minimize (total-cost)))\n";
  const auto converted = run_cli("convert " + dir + "/d.pddl " + dir + "/p.pddl -o " + dir + "/cc.yaml");
  ASSERT_EQ(converted.exit_code, 0) << converted.err;
  const auto back = run_cli("plan " + dir + "/cc.yaml --format plan");
  EXPECT_EQ(back.exit_code, 0) << back.err;
  EXPECT_NE(back.out.find("cost = 1000000000"), std::string::npos) << back.out;

  std::ofstream(dir + "/over.yaml")
      << "domain: o\npredicates:\n  b: []\nactions:\n"
         "  go: {add: [b], cost: 1000000001, duration: 1000000001}\ninit: []\ngoal: [b]\n";
  const auto over = run_cli("check " + dir + "/over.yaml");
  EXPECT_EQ(over.exit_code, 2);
  EXPECT_NE(over.err.find("cost of action 'go' must be a whole number from 0 to 1000000000, not '1000000001'"),
            std::string::npos)
      << over.err;
  EXPECT_NE(over.err.find("duration of action 'go' must be a whole number of ticks from 1 to 1000000000"),
            std::string::npos)
      << over.err;
}

}  // namespace
}  // namespace btforge
