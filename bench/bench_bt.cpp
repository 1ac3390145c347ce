// Ticking throughput of the tower tree in the symbolic world: the hot path of GA evaluation; and
// the speed checks that are no unit test's business (tests assert no wall-clock time).
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "btforge/bt/executor.hpp"
#include "btforge/bt/genome.hpp"
#include "btforge/bt/tree_file.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/symbolic_world.hpp"
#include "tests/support/blocksworld_yaml.hpp"

namespace {

using namespace btforge;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Tower {
  model::Domain domain;
  model::Grounded grounded;
  bt::Tree tree;
  Tower() {
    auto loaded = model::load_domain_file(std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml");
    if (!loaded.domain) throw std::runtime_error("tower3.yaml does not load");
    domain = std::move(*loaded.domain);
    auto g = model::ground(domain);
    if (!g.grounded) throw std::runtime_error("tower3.yaml does not ground");
    grounded = std::move(*g.grounded);
    auto parsed = bt::parse_genome(slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"),
                                   grounded.vocabulary);
    if (!parsed.ok()) throw std::runtime_error("tower3 solution genome does not parse");
    tree = parsed.tree;
  }
};

// Ticks of the tower tree once the tower stands: every tick walks all goal conditions.
void BM_TickTowerBuilt(benchmark::State& state) {
  static Tower tower;
  sim::SymbolicWorld world(tower.grounded);
  bt::Executor executor(tower.tree);
  while (executor.tick(world) == bt::Status::Running) {}
  const std::uint64_t before = executor.visits();
  for (auto _ : state) benchmark::DoNotOptimize(executor.tick(world));
  state.counters["node_visits_per_s"] =
      benchmark::Counter(static_cast<double>(executor.visits() - before), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TickTowerBuilt);

// Whole episodes from init to success, as the GA evaluates them.
void BM_TowerEpisode(benchmark::State& state) {
  static Tower tower;
  sim::SymbolicWorld world(tower.grounded);
  sim::EpisodeOptions options;
  std::uint64_t visits = 0, ticks = 0;
  for (auto _ : state) {
    const auto r = sim::run_episode(tower.tree, world, options, tower.domain.cost);
    visits += r.node_visits;
    ticks += r.ticks;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["node_visits_per_s"] = benchmark::Counter(static_cast<double>(visits), benchmark::Counter::kIsRate);
  state.counters["ticks_per_s"] = benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TowerEpisode);

// Grounding the 50-block Blocksworld: 2,651 literals and 5,000 actions
// (tests/model/grounding_test.cpp checks the counts).
void BM_GroundBlocksworld50(benchmark::State& state) {
  auto loaded = model::load_domain_text(model::testing::blocksworld_yaml(50), "bw50.yaml");
  if (!loaded.domain) throw std::runtime_error("the 50-block Blocksworld does not load");
  const model::Domain domain = std::move(*loaded.domain);
  for (auto _ : state) benchmark::DoNotOptimize(model::ground(domain).grounded);
}
BENCHMARK(BM_GroundBlocksworld50)->Unit(benchmark::kMillisecond);

// A 10 MiB genome of '(' is refused at its first token, in about the time of a short one
// (tests/bt/format_limits_test.cpp checks the message).
void BM_GenomeErrorOnHugeInput(benchmark::State& state) {
  static Tower tower;
  const std::string parens(10u << 20, '(');
  for (auto _ : state) benchmark::DoNotOptimize(bt::load_tree_text(parens, tower.grounded.vocabulary));
}
BENCHMARK(BM_GenomeErrorOnHugeInput)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
