// LivelockWatch (btforge/planner/pabt/livelock.hpp): a loop is the same state after the same action since
// the last clear(); anything else is progress.
#include "btforge/planner/pabt/livelock.hpp"

#include <gtest/gtest.h>

namespace btforge::planner {
namespace {

model::State state_of(std::size_t bits, std::initializer_list<std::size_t> set) {
  model::State s(bits);
  for (std::size_t b : set) s.set(b);
  return s;
}

TEST(LivelockWatch, SameStateAfterSameActionIsALoop) {
  LivelockWatch watch;
  const model::State a = state_of(130, {0, 64, 129});
  const model::State b = state_of(130, {1, 64});
  EXPECT_FALSE(watch.repeats(3, 7, a));
  EXPECT_FALSE(watch.repeats(4, 8, b));
  EXPECT_FALSE(watch.repeats(3, 9, a));  // the same state after another action: not yet a loop
  EXPECT_TRUE(watch.repeats(3, 7, a));
}

TEST(LivelockWatch, ClearForgetsWhatWasSeen) {
  LivelockWatch watch;
  const model::State a = state_of(10, {2, 5});
  EXPECT_FALSE(watch.repeats(0, 1, a));
  watch.clear();
  EXPECT_FALSE(watch.repeats(0, 1, a));
  EXPECT_TRUE(watch.repeats(0, 1, a));
}

TEST(LivelockWatch, StatesThatDifferInTheLastWordAreDifferent) {
  LivelockWatch watch;
  for (std::size_t bit = 0; bit < 200; ++bit) EXPECT_FALSE(watch.repeats(0, 1, state_of(200, {bit}))) << bit;
  EXPECT_TRUE(watch.repeats(0, 1, state_of(200, {199})));
}

}  // namespace
}  // namespace btforge::planner
