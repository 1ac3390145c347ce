// Scenario benchmark: planning time and executed actions for random Blocksworld.
// For each size, 20 instances (seeds 0..19, tests/support/blocksworld_gen.hpp); each instance is
// planned `--repeat` times and its fastest CPU time kept (other processes share the machine);
// the table gives the median over instances, and the executed actions of the planned tree run
// from init against 4N ("everything to the table, then build").
//
//   bench_planner_blocksworld [--repeat R] [--sizes 10,20,50] [--instances K] [--tall] [--pabt]
//                             [--reference] [--verbose] [--pddl DOMAIN PROBLEM...]
//
// What is timed is planner::solve (PA-BT, its quality passes, the search when PA-BT gives up);
// --pabt times planner::plan alone. --tall draws states with a few tall towers (a block goes on
// the table with probability 1/12 instead of 1/4), closer to the IPC-2000 instances.
// --reference adds the optimum of each instance from a Blocksworld-specific solver
// (tests/support/blocksworld_reference.hpp, never part of the planner): "optimum / N" and the
// executed actions over the optimum, medians over the instances it proved optimal (the first
// over all instances, the second over those solved); --verbose
// prints each instance's figures to stderr. --pddl plans 4-operator Blocksworld problems read
// from PDDL files instead (one row over all of them), e.g. the IPC-2000 instances.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <tuple>
#include <memory>
#include <string>
#include <vector>

#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/solve.hpp"
#include "bench/planner/bench_util.hpp"
#include "tests/support/blocksworld_reference.hpp"
#include "tests/support/blocksworld_gen.hpp"

using namespace btforge;
using bench::cpu_seconds;
using bench::median;

namespace {

struct Instance {
  std::string name;
  int blocks = 0;
  std::unique_ptr<model::Domain> domain;
  planner::testing::BlocksworldState init, goal;  // for the reference solver
};

// Splits "on(a,b)" into its predicate and arguments.
std::vector<std::string> split_literal(const std::string& name) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : name) {
    if (c == '(' || c == ',' || c == ')') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

// A 4-operator Blocksworld problem in PDDL (IPC-2000's), with its init and goal read back from
// the ground literals' names for the reference solver.
Instance load_pddl(const std::string& domain_path, const std::string& problem_path) {
  Instance in;
  in.name = problem_path;
  auto lr = model::load_pddl_files(domain_path, problem_path);
  if (!lr.domain) {
    for (const auto& d : lr.diagnostics) std::fprintf(stderr, "%s\n", d.message.c_str());
    return in;
  }
  in.domain = std::make_unique<model::Domain>(std::move(*lr.domain));
  auto gr = model::ground(*in.domain);
  if (!gr.grounded) return in;
  const model::Grounded& g = *gr.grounded;
  std::map<std::string, int> index;
  const auto id = [&](const std::string& b) {
    auto [it, fresh] = index.emplace(b, static_cast<int>(index.size()));
    if (fresh) {
      in.init.below.push_back(-1);
      in.goal.below.push_back(-1);
    }
    return it->second;
  };
  for (std::size_t l = 0; l < g.literal_count(); ++l) {
    const auto parts = split_literal(g.literal_names[l]);
    if (parts.size() == 2) id(parts[1]);
    if (parts.size() == 3) id(parts[1]), id(parts[2]);
  }
  const planner::Problem p = planner::Problem::from_grounded(g);
  for (std::size_t l = 0; l < g.literal_count(); ++l) {
    const auto parts = split_literal(g.literal_names[l]);
    if (p.init.test(l) && parts.size() == 3 && parts[0] == "on")
      in.init.below[bt::to_index(id(parts[1]))] = id(parts[2]);
  }
  for (model::LiteralId l : p.goal) {
    const auto parts = split_literal(g.literal_name(l));
    if (parts.size() == 3 && parts[0] == "on") in.goal.below[bt::to_index(id(parts[1]))] = id(parts[2]);
  }
  in.blocks = static_cast<int>(index.size());
  return in;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3, instances = 20;
  std::uint64_t table_one_in = 4;
  bool pabt_only = false, reference = false, verbose = false;
  std::string pddl_domain;
  std::vector<std::string> pddl_problems;
  std::vector<int> sizes{10, 20, 50};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
      repeat = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--instances") && i + 1 < argc)
      instances = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--tall"))
      table_one_in = 12;
    else if (!std::strcmp(argv[i], "--verbose"))
      verbose = true;
    else if (!std::strcmp(argv[i], "--pddl") && i + 1 < argc) {
      pddl_domain = argv[++i];
      while (i + 1 < argc && argv[i + 1][0] != '-') pddl_problems.push_back(argv[++i]);
    } else if (!std::strcmp(argv[i], "--reference"))
      reference = true;
    else if (!std::strcmp(argv[i], "--pabt"))
      pabt_only = true;
    else if (!std::strcmp(argv[i], "--sizes") && i + 1 < argc) {
      sizes.clear();
      for (char* t = std::strtok(argv[++i], ","); t; t = std::strtok(nullptr, ",")) sizes.push_back(std::atoi(t));
    }
  }
  std::printf(
      "| blocks | instances solved | median plan CPU ms | max plan CPU ms | median wall ms | median nodes | median "
      "expansions | executed / 4N median | mean | max | executed / N median | trees not by PA-BT |%s\n",
      reference ? " optimum proved | optimum / N median | executed / optimum median, max |" : "");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|%s\n", reference ? "---|---|---|" : "");
  // One table row: the instances `load(k)` for k < count, of `blocks` blocks each (0: various).
  const auto row = [&](const std::string& label, int count, const std::function<Instance(int)>& load) {
    std::vector<double> cpu, wall, nodes, exps, ratio, per_block, opt_per_block, over_opt;
    int solved = 0, not_pabt = 0;
    for (int k = 0; k < count; ++k) {
      Instance in = load(k);
      if (!in.domain) std::exit(1);
      auto gr = model::ground(*in.domain);
      if (!gr.grounded) std::exit(1);
      const planner::Problem p = planner::Problem::from_grounded(*gr.grounded);
      const int blocks = in.blocks;
      double best_cpu = 1e9, best_wall = 1e9;
      planner::Result r;
      for (int rep = 0; rep < repeat; ++rep) {
        const double c0 = cpu_seconds();
        const auto w0 = std::chrono::steady_clock::now();
        r = pabt_only ? planner::plan(p) : planner::solve(p);
        best_cpu = std::min(best_cpu, cpu_seconds() - c0);
        best_wall = std::min(best_wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
      }
      bench::BlocksworldReference ref;
      if (reference) {
        ref = bench::blocksworld_reference(in.init, in.goal);
        if (ref.optimal) opt_per_block.push_back(2.0 * ref.moves / blocks);
      }
      if (r.status != planner::Status::Solved) {
        std::fprintf(stderr, "%s: %s: %s", in.name.c_str(), planner::to_string(r.status), r.reason.c_str());
        if (reference) std::fprintf(stderr, " (optimum %d, %.2fN)", 2 * ref.moves, 2.0 * ref.moves / blocks);
        std::fprintf(stderr, "\n");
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
      if (reference) {
        if (ref.optimal) over_opt.push_back(static_cast<double>(r.stats.executed_actions) / (2.0 * ref.moves));
        if (verbose)
          std::fprintf(stderr, "%s: %d blocks, executed %llu (%.2fN, %s), optimum %d (%.2fN)%s\n", in.name.c_str(),
                       blocks, static_cast<unsigned long long>(r.stats.executed_actions),
                       static_cast<double>(r.stats.executed_actions) / blocks, r.method.c_str(), 2 * ref.moves,
                       2.0 * ref.moves / blocks, ref.optimal ? "" : " (not proved)");
      }
    }
    double mean = 0;
    for (double x : ratio) mean += x;
    mean /= ratio.empty() ? 1 : static_cast<double>(ratio.size());
    std::printf("| %s | %d/%d | %.2f | %.2f | %.2f | %.0f | %.0f | %.2f | %.2f | %.2f | %.2f | %d |", label.c_str(),
                solved, count, median(cpu), cpu.empty() ? 0.0 : *std::max_element(cpu.begin(), cpu.end()), median(wall),
                median(nodes), median(exps), median(ratio), mean,
                ratio.empty() ? 0.0 : *std::max_element(ratio.begin(), ratio.end()), median(per_block), not_pabt);
    if (reference)
      std::printf(" %zu | %.2f | %.2f, %.2f |", over_opt.size(), median(opt_per_block), median(over_opt),
                  over_opt.empty() ? 0.0 : *std::max_element(over_opt.begin(), over_opt.end()));
    std::printf("\n");
    std::fflush(stdout);
  };
  if (!pddl_domain.empty()) {
    row("PDDL " + std::to_string(pddl_problems.size()) + " files", static_cast<int>(pddl_problems.size()),
        [&](int k) { return load_pddl(pddl_domain, pddl_problems[bt::to_index(k)]); });
    return 0;
  }
  for (int blocks : sizes)
    row(std::to_string(blocks), instances, [&](int seed) {
      Instance in;
      in.name = "blocks " + std::to_string(blocks) + " seed " + std::to_string(seed);
      in.blocks = blocks;
      auto lr = model::load_domain_text(
          planner::testing::blocksworld_yaml(blocks, static_cast<std::uint64_t>(seed), table_one_in), "bw");
      if (lr.domain) in.domain = std::make_unique<model::Domain>(std::move(*lr.domain));
      std::tie(in.init, in.goal) =
          planner::testing::blocksworld_instance(blocks, static_cast<std::uint64_t>(seed), table_one_in);
      return in;
    });
  return 0;
}
