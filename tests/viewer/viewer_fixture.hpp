#pragma once
// Shared by the viewer tests: tower3, and episodes run once with the recorder and once without
// it (the reference a recording must agree with), driving the executor by hand as
// sim::run_episode does (sim::SettlePause included).
#include <memory>
#include <string>
#include <vector>

#include "btforge/bt/executor.hpp"
#include "btforge/sim/episode.hpp"
#include "tests/common/domain_fixture.hpp"
#include "btforge/viewer/recorder.hpp"

namespace btforge::testing {

inline const LoadedTestDomain& tower() {
  static const LoadedTestDomain d("domains/tower3.yaml");
  return d;
}

inline bt::Tree tower_tree() { return tower().tree(slurp(source_path("tests/data/tower3.solution.genome"))); }

// Runs `tree` in `world` with a recorder, as `btforge run --record` does.
inline viewer::Recording record_episode(const model::Grounded& grounded, const bt::Tree& tree, sim::EpisodeWorld& world,
                                        const std::string& world_name, std::uint64_t seed,
                                        sim::EpisodeResult* result_out = nullptr) {
  viewer::EpisodeRecorder recorder(grounded, world, world_name);
  sim::EpisodeOptions options;
  options.seed = seed;
  options.max_ticks = 400;
  options.on_status_change = recorder.status_sink();
  recorder.observe_tree(0, tree);
  const sim::EpisodeResult result = sim::run_episode(tree, recorder.world(), options, grounded.domain->cost);
  recorder.finish(result, seed);
  if (result_out) *result_out = result;
  return recorder.recording();
}

// What the executor itself reports after every tick, without any recorder: statuses
// (Executor::last_status) and, through `after_tick`, whatever the test reads from the world.
struct ReferenceTick {
  std::vector<bt::Status> status;
  bool paused = false;  // the world settled; the tree was not ticked
};
template <typename AfterTick>
std::vector<ReferenceTick> reference_episode(const bt::Tree& tree, sim::EpisodeWorld& world, std::uint64_t seed,
                                             std::uint64_t ticks, AfterTick after_tick) {
  world.reset(seed);
  bt::Executor executor(tree);
  sim::SettlePause settle(sim::EpisodeOptions{}.settle_ticks);
  std::vector<ReferenceTick> out;
  for (std::uint64_t t = 0; t < ticks; ++t) {
    const bool paused = settle.pauses(world);
    if (paused)
      world.advance();
    else
      executor.tick(world);
    out.push_back({executor.last_status(), paused});
    after_tick(t);
  }
  return out;
}

}  // namespace btforge::testing
