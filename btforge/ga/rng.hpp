#pragma once
// The GA's one random generator, passed down explicitly (docs/ARCHITECTURE.md, "Randomness and reproducibility").
// xoshiro256** rather than std::mt19937_64 + <random> distributions: the distributions are implementation-defined, and
// a checkpoint must restore the exact stream, so the state is four words we can write out.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace btforge::ga {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }
  void reseed(std::uint64_t seed);

  std::uint64_t next();
  // Uniform in [0, n); n > 0. Unbiased (rejection).
  std::uint64_t below(std::uint64_t n);
  // A uniform position in a table of n > 0 entries: below(n) as the index type, so the draw is the same.
  std::size_t index_below(std::size_t n) { return static_cast<std::size_t>(below(n)); }
  // A uniform entry of a non-empty table.
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[index_below(v.size())];
  }
  // Uniform int in [lo, hi].
  std::int64_t between(std::int64_t lo, std::int64_t hi);
  // Uniform in [0, 1).
  double uniform();
  bool chance(double p) { return uniform() < p; }

  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) {
      const std::size_t j = index_below(i);
      std::swap(v[i - 1], v[j]);
    }
  }

  using State = std::array<std::uint64_t, 4>;
  const State& state() const { return s_; }
  void set_state(const State& s) { s_ = s; }

 private:
  State s_{};
};

}  // namespace btforge::ga
