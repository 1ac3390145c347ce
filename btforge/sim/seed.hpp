#pragma once
// Seed derivation: every random stream (an episode, a GA run's parts) gets its own seed mixed
// from its parents, so results do not depend on evaluation order or thread count.
#include <cstdint>
#include <string_view>

namespace btforge::sim {

// SplitMix64's finaliser (Steele, Lea, Flood 2014): a cheap bijective mix with good avalanche.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

constexpr std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) { return mix64(a ^ mix64(b)); }

// FNV-1a: a stable hash of text (std::hash is not stable across builds).
constexpr std::uint64_t stable_hash(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

// The seed of episode `index` of a run seeded with `run_seed` (run, compare, the benchmarks).
constexpr std::uint64_t episode_seed(std::uint64_t run_seed, std::uint64_t index) { return mix_seed(run_seed, index); }

// The seed of episode `index` of one stream of a run: the GA gives every genome its own stream,
// keyed by the stable_hash of its canonical text, so a genome meets the same episodes whichever
// rank, thread or generation evaluates it.
constexpr std::uint64_t episode_seed(std::uint64_t run_seed, std::uint64_t stream, std::uint64_t index) {
  return mix64(mix64(mix64(run_seed) ^ stream) + index);
}

// A uniform double in [0, 1) from 64 random bits, as libstdc++'s
// std::uniform_real_distribution<double>(0, 1) makes it from one std::mt19937_64 draw (x / 2^64,
// kept below 1). The distribution's algorithm is the standard library's choice and differs
// between them; this function is ours, so a seeded stream means the same on every library.
inline double unit_interval(std::uint64_t bits) {
  const double u = static_cast<double>(bits) * 0x1.0p-64;
  return u < 1.0 ? u : 0x1.fffffffffffffp-1;
}

// The random-failure draws of one action start, shared by the symbolic and the physics world
// (docs/ARCHITECTURE.md "The action contract"): start number `start` of an episode seeded with
// `episode_seed` (counted from 0 at reset: every start that passes its preconditions, bookkeeping
// actions excepted) has a sub-stream of its own, so the same seed fails the same starts in both
// worlds whatever each draws for drops and knocks, and whatever the skills' timing.
struct ActionFailureDraw {
  bool fails = false;
  // Physics only: where in the part of the skill before its effect the failure comes, in [0, 1).
  double when = 0.0;
};
inline constexpr std::uint64_t kActionFailureStream = stable_hash("action failure");
// Draw 0 says whether the start fails, draw 1 when: SplitMix64's outputs from the start's seed.
inline ActionFailureDraw action_failure_draw(std::uint64_t episode_seed, std::uint64_t start, double probability) {
  const std::uint64_t s = mix_seed(episode_seed ^ kActionFailureStream, start);
  ActionFailureDraw d;
  d.fails = probability > 0.0 && unit_interval(mix64(s)) < probability;
  if (d.fails) d.when = unit_interval(mix64(s + 0x9e3779b97f4a7c15ULL));
  return d;
}

}  // namespace btforge::sim
