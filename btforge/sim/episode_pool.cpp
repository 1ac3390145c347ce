#include "btforge/sim/episode_pool.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace btforge::sim {

struct EpisodePool::Impl {
  WorldFactory factory;
  int threads;
  std::mutex factory_mutex;
  tbb::task_arena arena;
  tbb::enumerable_thread_specific<std::unique_ptr<EpisodeWorld>> worlds;

  // Capped at the machine's threads: oneTBB would print a warning for the workers it cannot give
  // (the result never depends on the count).
  Impl(WorldFactory f, int t)
      : factory(std::move(f)),
        threads(t > 0 ? std::min(t, tbb::info::default_concurrency()) : t),
        arena(threads > 0 ? threads : tbb::task_arena::automatic) {}

  EpisodeWorld& world() {
    auto& w = worlds.local();
    if (!w) {
      std::lock_guard<std::mutex> lock(factory_mutex);
      w = factory();
    }
    return *w;
  }
};

EpisodePool::EpisodePool(WorldFactory factory, int threads)
    : impl_(std::make_unique<Impl>(std::move(factory), threads)) {}

EpisodePool::~EpisodePool() = default;

int EpisodePool::concurrency() const { return impl_->threads == 1 ? 1 : impl_->arena.max_concurrency(); }

bool EpisodePool::run(std::size_t jobs, const std::function<void(std::size_t, EpisodeWorld&)>& job,
                      const std::function<bool()>& cancel) {
  std::atomic<bool> cancelled{false};
  auto one = [&](std::size_t i) {
    if (cancelled.load(std::memory_order_relaxed)) return;
    if (cancel && cancel()) {
      cancelled.store(true);
      return;
    }
    job(i, impl_->world());
  };
  if (impl_->threads == 1) {
    for (std::size_t i = 0; i < jobs; ++i) one(i);
  } else {
    impl_->arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, jobs, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) one(i);
      });
    });
  }
  return !cancelled.load();
}

}  // namespace btforge::sim
