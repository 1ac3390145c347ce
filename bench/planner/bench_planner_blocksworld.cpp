// Scenario benchmark: planning time and executed actions for random Blocksworld (issue 3).
// For each size, 20 instances (seeds 0..19, tests/planner/blocksworld_gen.hpp); each instance is
// planned `--repeat` times and its fastest CPU time kept (other processes share the machine);
// the table gives the median over instances, and the executed actions of the planned tree run
// from init against 4N ("everything to the table, then build").
//
//   bench_planner_blocksworld [--repeat R] [--sizes 10,20,50] [--instances K] [--tall] [--pabt]
//
// What is timed is planner::solve (PA-BT, its quality passes, the search when PA-BT gives up);
// --pabt times planner::plan alone. --tall draws states with a few tall towers (a block goes on
// the table with probability 1/12 instead of 1/4), closer to the IPC-2000 instances.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "model/domain.hpp"
#include "model/grounding.hpp"
#include "planner/pabt.hpp"
#include "planner/solve.hpp"
#include "bench/planner/bench_util.hpp"
#include "tests/planner/blocksworld_gen.hpp"

using namespace btforge;
using bench::cpu_seconds;
using bench::median;

namespace {}  // namespace

int main(int argc, char** argv) {
  int repeat = 3, instances = 20;
  std::uint64_t table_one_in = 4;
  bool pabt_only = false;
  std::vector<int> sizes{10, 20, 50};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
      repeat = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--instances") && i + 1 < argc)
      instances = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--tall"))
      table_one_in = 12;
    else if (!std::strcmp(argv[i], "--pabt"))
      pabt_only = true;
    else if (!std::strcmp(argv[i], "--sizes") && i + 1 < argc) {
      sizes.clear();
      for (char* t = std::strtok(argv[++i], ","); t; t = std::strtok(nullptr, ",")) sizes.push_back(std::atoi(t));
    }
  }
  std::printf(
      "| blocks | instances solved | median plan CPU ms | max plan CPU ms | median wall ms | median nodes | median "
      "expansions | executed / 4N median | mean | max | executed / N median | trees not by PA-BT |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int blocks : sizes) {
    std::vector<double> cpu, wall, nodes, exps, ratio, per_block;
    int solved = 0, not_pabt = 0;
    for (int seed = 0; seed < instances; ++seed) {
      auto lr = model::load_domain_text(
          planner::testing::blocksworld_yaml(blocks, static_cast<std::uint64_t>(seed), table_one_in), "bw");
      if (!lr.domain) return 1;
      auto domain = std::make_unique<model::Domain>(std::move(*lr.domain));
      auto gr = model::ground(*domain);
      if (!gr.grounded) return 1;
      const planner::Problem p = planner::Problem::from_grounded(*gr.grounded);
      double best_cpu = 1e9, best_wall = 1e9;
      planner::Result r;
      for (int k = 0; k < repeat; ++k) {
        const double c0 = cpu_seconds();
        const auto w0 = std::chrono::steady_clock::now();
        r = pabt_only ? planner::plan(p) : planner::solve(p);
        best_cpu = std::min(best_cpu, cpu_seconds() - c0);
        best_wall = std::min(best_wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
      }
      if (r.status != planner::Status::Solved) {
        std::fprintf(stderr, "blocks %d seed %d: %s: %s\n", blocks, seed, planner::to_string(r.status),
                     r.reason.c_str());
        continue;
      }
      ++solved;
      cpu.push_back(best_cpu * 1e3);
      wall.push_back(best_wall * 1e3);
      nodes.push_back(static_cast<double>(r.stats.nodes));
      exps.push_back(static_cast<double>(r.stats.expansions));
      ratio.push_back(static_cast<double>(r.stats.executed_actions) / (4.0 * blocks));
      per_block.push_back(static_cast<double>(r.stats.executed_actions) / blocks);
      not_pabt += r.method != "pabt";
    }
    double mean = 0;
    for (double x : ratio) mean += x;
    mean /= ratio.empty() ? 1 : static_cast<double>(ratio.size());
    std::printf("| %d | %d/%d | %.2f | %.2f | %.2f | %.0f | %.0f | %.2f | %.2f | %.2f | %.2f | %d |\n", blocks, solved,
                instances, median(cpu), cpu.empty() ? 0.0 : *std::max_element(cpu.begin(), cpu.end()), median(wall),
                median(nodes), median(exps), median(ratio), mean,
                ratio.empty() ? 0.0 : *std::max_element(ratio.begin(), ratio.end()), median(per_block), not_pabt);
  }
  return 0;
}
