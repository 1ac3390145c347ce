#include "btforge/sim/episode_batch.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <optional>

#include "btforge/sim/seed.hpp"

namespace btforge::sim {

namespace {

// Episodes run in rounds of this many per thread, each round's results taken in order before the
// next starts: memory stays bounded for a billion episodes, and the summary adds in episode order.
constexpr std::size_t kRoundPerThread = 16;

}  // namespace

EpisodeOptions EpisodeSettings::options(std::uint64_t seed) const {
  EpisodeOptions o;
  o.max_ticks = max_ticks;
  o.until = until;
  o.seed = seed;
  return o;
}

EpisodeResult EpisodeSettings::run(const bt::Tree& tree, EpisodeWorld& world, const EpisodeOptions& options) const {
  return run_episode ? run_episode(tree, world, options, weights) : sim::run_episode(tree, world, options, weights);
}

void EpisodeSummary::add(const EpisodeResult& r) {
  ++episodes;
  successes += r.outcome == Outcome::Success;
  goals_reached += r.unmet_goals.empty() && r.outcome != Outcome::Error;
  failures_recovered += r.failures_recovered;
  ticks += static_cast<double>(r.ticks);
  cost += r.cost;
  sim_seconds += r.sim_seconds;
}

BatchResult run_batch(const bt::Tree& tree, EpisodePool& pool, const BatchSettings& settings,
                      const BatchCallbacks& callbacks) {
  BatchResult out;
  out.summary.requested = settings.episodes;
  const std::size_t round = static_cast<std::size_t>(std::max(1, pool.concurrency())) * kRoundPerThread;
  std::atomic<std::size_t> done{0}, successes{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  const auto fail = [&](std::string error) {
    const std::lock_guard<std::mutex> lock(error_mutex);
    if (out.error.empty()) out.error = std::move(error);
    failed.store(true);
  };
  std::vector<std::optional<EpisodeResult>> slots;
  for (std::size_t first = 0; first < settings.episodes; first += round) {
    const std::size_t n = std::min(round, settings.episodes - first);
    slots.assign(n, std::nullopt);
    const bool finished = pool.run(
        n,
        [&](std::size_t j, EpisodeWorld& pool_world) {
          const std::size_t i = first + j;
          const std::uint64_t seed = episode_seed(settings.seed, i);
          EpisodeOptions options = settings.episode.options(seed);
          // Within the episode too: a stop waits for no physics episode to end.
          if (callbacks.stop) options.stop = [&] { return failed.load() || callbacks.stop(); };
          EpisodeWorld* world = &pool_world;
          const bool observed = settings.observer != nullptr && settings.observer->observes(i);
          if (observed)
            if (std::string error = settings.observer->before(i, world, options); !error.empty())
              return fail(std::move(error));
          EpisodeResult r = settings.episode.run(tree, *world, options);
          if (r.interrupted) return;  // no result: the batch ends before this episode
          if (observed)
            if (std::string error = settings.observer->after(i, r, seed); !error.empty()) return fail(std::move(error));
          const std::size_t succeeded = successes += r.outcome == Outcome::Success;
          slots[j] = std::move(r);
          if (callbacks.progress) callbacks.progress(++done, succeeded);
        },
        [&] { return failed.load() || (callbacks.stop && callbacks.stop()); });
    // Only the episodes before the first one missing count: the summary of a stopped batch is
    // that of episodes 0 .. k-1, whatever the thread count.
    std::size_t k = 0;
    for (; k < n && slots[k]; ++k) {
      const EpisodeResult& r = *slots[k];
      out.summary.add(r);
      if (callbacks.on_result) callbacks.on_result(first + k, episode_seed(settings.seed, first + k), r);
      if (settings.keep_results) out.results.push_back(std::move(*slots[k]));
    }
    if (!finished || k < n) {
      out.summary.interrupted = out.error.empty();
      break;
    }
  }
  return out;
}

}  // namespace btforge::sim
