#pragma once
// The physics world's disturbances (model::Disturbances, the domain's disturbances: section or
// the command's --drop, --knock, --action-failure): when a carried brick is dropped, whether a
// placed brick is knocked back to its start, when a skill fails at random. DisturbanceDraws
// makes the drop and knock draws of an episode from one generator seeded by reset(seed), in the
// order the world asks, and the random failures from each start's own sub-stream of that seed
// (sim::action_failure_draw, which the symbolic world draws from too), so an episode is
// reproducible bit for bit and fails the same starts as the symbolic episode of its seed. What the world then does to
// the scene (release the brick, put it back, fail the skill) is in disturbances.cpp, as part of PhysicsWorld::Impl
// (physics_world_impl.hpp).
#include <cstdint>
#include <optional>
#include <random>

#include "btforge/model/domain.hpp"

namespace btforge::sim::physics {

class DisturbanceDraws {
 public:
  model::Disturbances probabilities;

  // A new episode: the generator restarts from `seed` and no drop is due.
  void reset(std::uint64_t seed);
  // A carry of `seconds` starts at `now`: a drop is due within it with drop_probability (two draws
  // when that is positive, none otherwise; none is due when `seconds` is 0); any earlier drop is
  // called off.
  void carry_started(double now, double seconds);
  // The brick in the hand was let go: a drop scheduled for it is called off.
  void cancel_drop() { drop_at_.reset(); }
  // A drop is due at or before `now`.
  bool drop_due(double now) const { return drop_at_ && now >= *drop_at_ - 1e-12; }
  // When the drop is due, if one is.
  const std::optional<double>& drop_at() const { return drop_at_; }
  // A brick was placed: true with knock_probability (one draw when that is positive).
  bool knock();
  // A skill starts (the next start since reset): with action_failure_probability, the fraction
  // of the part of the skill before its effect after which it fails; none when it does not fail.
  // Takes nothing from the drops' and knocks' generator.
  std::optional<double> action_failure();

 private:
  // Uniform in [0, 1) from 53 random bits: the same on every standard library.
  double uniform01() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

  std::mt19937_64 rng_;
  std::uint64_t seed_ = 0;
  std::uint64_t starts_ = 0;
  std::optional<double> drop_at_;
};

}  // namespace btforge::sim::physics
