// Planning time in-process (Google Benchmark). The domain is loaded and grounded once; what is
// timed is planner::plan (analysis + PA-BT + the verifying run from init).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "tests/support/blocksworld_gen.hpp"

namespace {

using namespace btforge;

struct Loaded {
  std::unique_ptr<model::Domain> domain;
  std::unique_ptr<model::Grounded> grounded;
};

Loaded load(model::LoadResult lr) {
  Loaded l;
  if (!lr.domain) return l;
  l.domain = std::make_unique<model::Domain>(std::move(*lr.domain));
  auto gr = model::ground(*l.domain);
  if (gr.grounded) l.grounded = std::make_unique<model::Grounded>(std::move(*gr.grounded));
  return l;
}

const Loaded& tower3() {
  static const Loaded l = load(model::load_domain_file(std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml"));
  return l;
}

void BM_PlanTower3(benchmark::State& state) {
  const auto& l = tower3();
  const planner::Problem p = planner::Problem::from_grounded(*l.grounded);
  std::size_t nodes = 0;
  for (auto _ : state) {
    planner::Result r = planner::plan(p);
    if (r.status != planner::Status::Solved) state.SkipWithError(r.reason.c_str());
    nodes = r.stats.nodes;
    benchmark::DoNotOptimize(r);
  }
  state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_PlanTower3)->Unit(benchmark::kMicrosecond);

void BM_PlanTower3ReusingAnalysis(benchmark::State& state) {
  const auto& l = tower3();
  const planner::Analysis analysis(planner::Problem::from_grounded(*l.grounded));
  for (auto _ : state) {
    planner::Result r = planner::plan(analysis);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_PlanTower3ReusingAnalysis)->Unit(benchmark::kMicrosecond);

void BM_AnalyseTower3(benchmark::State& state) {
  const auto& l = tower3();
  const planner::Problem p = planner::Problem::from_grounded(*l.grounded);
  for (auto _ : state) {
    planner::Analysis a(p);
    benchmark::DoNotOptimize(&a);
  }
}
BENCHMARK(BM_AnalyseTower3)->Unit(benchmark::kMicrosecond);

// Random Blocksworld: each iteration plans the next of 20 instances (seeds 0..19), so the
// reported time is the mean over instances (bench_planner_blocksworld gives the median).
void BM_PlanBlocksworld(benchmark::State& state) {
  const int blocks = static_cast<int>(state.range(0));
  std::vector<Loaded> instances;
  for (std::uint64_t seed = 0; seed < 20; ++seed)
    instances.push_back(load(model::load_domain_text(planner::testing::blocksworld_yaml(blocks, seed), "bw")));
  std::size_t i = 0;
  double executed = 0, plans = 0;
  for (auto _ : state) {
    const auto& l = instances[i++ % instances.size()];
    planner::Result r = planner::plan(planner::Problem::from_grounded(*l.grounded));
    if (r.status != planner::Status::Solved) state.SkipWithError(r.reason.c_str());
    executed += static_cast<double>(r.stats.executed_actions);
    plans += 1;
    benchmark::DoNotOptimize(r);
  }
  state.counters["actions_per_4N"] = executed / plans / (4.0 * blocks);
}
BENCHMARK(BM_PlanBlocksworld)->Arg(10)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
